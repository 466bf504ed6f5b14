def t_happy_three_times_new_colour_each():
    """Lights up only for the first sound (wrong: a colour each time)."""
    set_leds(color="red", duration=1.0)
    for i in range(3):
        play_sound(sound="happy")
        wait(seconds=1.2)
