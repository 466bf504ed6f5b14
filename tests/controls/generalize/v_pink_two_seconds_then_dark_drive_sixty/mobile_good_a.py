def v_pink_two_seconds_then_dark_drive_sixty():
    """Pink for 2 s standing still, light off, then drive 0.6 m."""
    set_light(color="pink")
    wait(seconds=2.0)
    lights_off()
    move_forward(distance=0.6)
