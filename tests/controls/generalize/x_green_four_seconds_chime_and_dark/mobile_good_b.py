def x_green_four_seconds_chime_and_dark():
    """Green timed out by its duration, the chime as it goes, then off after the chime."""
    set_light(color="green", brightness=0.7)
    wait(seconds=4.0)
    play_sound(sound="chime")
    wait(seconds=0.8)
    lights_off()
    wait(seconds=0.2)
