def g_sleepy_droop_faint_blue():
    """The head droops but the blue is at full brightness (wrong: not faint)."""
    set_light(color="blue")
    tilt_head(angle=0.6, speed=0.3)
    wait(seconds=2.0)
