def g_sleepy_droop_faint_blue():
    """A slow dim blue pulse, the head nodding off in two stages."""
    set_light(color="blue", pattern="pulse", brightness=0.4)
    tilt_head(angle=0.3, speed=0.4)
    wait(seconds=1.0)
    tilt_head(angle=0.15, speed=0.5)
    tilt_head(angle=0.7, speed=0.3)
    wait(seconds=1.5)
