def g_sleepy_droop_faint_blue():
    """A slow dim blue pulse, the nose dipping, then lying down."""
    set_leds(color="blue", pattern="pulse", brightness=0.35)
    set_body_pose(pitch=0.3, speed_scale=0.3)
    wait(seconds=1.0)
    lie_down(speed_scale=0.3)
    wait(seconds=1.5)
