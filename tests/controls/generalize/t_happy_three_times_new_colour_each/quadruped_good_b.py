def t_happy_three_times_new_colour_each():
    """Pink, white and orange pulses, each with a happy sound."""
    set_leds(color="pink", pattern="pulse", duration=1.0)
    play_sound(sound="happy")
    wait(seconds=1.2)
    set_leds(color="white", pattern="pulse", duration=1.0)
    play_sound(sound="happy")
    wait(seconds=1.2)
    set_leds(color="orange", pattern="pulse", duration=1.0)
    play_sound(sound="happy")
    wait(seconds=1.2)
