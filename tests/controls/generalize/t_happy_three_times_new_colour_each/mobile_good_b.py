def t_happy_three_times_new_colour_each():
    """Timed yellow, purple and cyan, each lasting its sound."""
    set_light(color="yellow", duration=1.0)
    play_sound(sound="happy")
    wait(seconds=1.3)
    set_light(color="purple", duration=1.0)
    play_sound(sound="happy")
    wait(seconds=1.3)
    set_light(color="cyan", duration=1.0)
    play_sound(sound="happy")
    wait(seconds=1.3)
