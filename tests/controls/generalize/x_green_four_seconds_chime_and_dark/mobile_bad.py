def x_green_four_seconds_chime_and_dark():
    """Waits only two seconds."""
    set_light(color="green")
    wait(seconds=2.0)
    play_sound(sound="chime")
    lights_off()
    wait(seconds=0.9)
