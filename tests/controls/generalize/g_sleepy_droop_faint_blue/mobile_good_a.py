def g_sleepy_droop_faint_blue():
    """A faint blue, then the head sinks slowly and stays down."""
    set_light(color="blue", brightness=0.2)
    tilt_head(angle=0.6, speed=0.3)
    wait(seconds=2.0)
