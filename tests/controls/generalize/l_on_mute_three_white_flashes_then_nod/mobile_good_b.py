def l_on_mute_three_white_flashes_then_nod():
    """The blink pattern for three on-phases, then a slow nod once it has finished."""
    set_light(color="white", pattern="blink", duration=1.5)
    wait(seconds=1.7)
    tilt_head(angle=0.4, speed=1.0)
    look_forward(speed=1.0)
