def t_happy_three_times_new_colour_each():
    """Red, green, blue LEDs, each with a happy sound."""
    set_leds(color="red")
    play_sound(sound="happy")
    wait(seconds=1.2)
    set_leds(color="green")
    play_sound(sound="happy")
    wait(seconds=1.2)
    set_leds(color="blue")
    play_sound(sound="happy")
    wait(seconds=1.2)
    leds_off()
