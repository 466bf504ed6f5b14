def l_on_mute_three_white_flashes_then_nod():
    """A beep with every flash (wrong: on mute, no beeps)."""
    for i in range(3):
        set_light(color="white")
        play_sound(sound="beep")
        wait(seconds=0.4)
        lights_off()
        wait(seconds=0.4)
    tilt_head(angle=0.3)
    tilt_head(angle=0.0)
