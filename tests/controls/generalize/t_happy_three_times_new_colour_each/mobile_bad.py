def t_happy_three_times_new_colour_each():
    """The same green for all three (wrong: a different colour each time)."""
    set_light(color="green")
    for i in range(3):
        play_sound(sound="happy")
        wait(seconds=1.2)
    lights_off()
