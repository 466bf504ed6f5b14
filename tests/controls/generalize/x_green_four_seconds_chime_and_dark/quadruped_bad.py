def x_green_four_seconds_chime_and_dark():
    """Chimes but leaves the light on."""
    set_leds(color="green")
    wait(seconds=4.0)
    play_sound(sound="chime")
    wait(seconds=0.9)
