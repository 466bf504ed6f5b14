def t_happy_three_times_new_colour_each():
    """Red, green, blue: each set just before a happy sound."""
    set_light(color="red")
    play_sound(sound="happy")
    wait(seconds=1.2)
    set_light(color="green")
    play_sound(sound="happy")
    wait(seconds=1.2)
    set_light(color="blue")
    play_sound(sound="happy")
    wait(seconds=1.2)
    lights_off()
