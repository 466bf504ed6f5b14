def x_green_four_seconds_chime_and_dark():
    """Off first, then the chime right after."""
    set_leds(color="green", brightness=0.5)
    wait(seconds=4.0)
    leds_off()
    play_sound(sound="chime")
    wait(seconds=0.9)
