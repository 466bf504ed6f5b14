def x_green_four_seconds_chime_and_dark():
    """Green, 4 s, chime and off together."""
    set_light(color="green")
    wait(seconds=4.0)
    play_sound(sound="chime")
    lights_off()
    wait(seconds=0.9)
