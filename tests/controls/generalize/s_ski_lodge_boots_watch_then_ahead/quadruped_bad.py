def s_ski_lodge_boots_watch_then_ahead():
    """Only glances at them once as they arrive, then stares ahead (wrong: it doesn't keep an eye on them)."""
    wait(seconds=1.0)
    set_body_pose(yaw=0.3)
    stand()
    wait(seconds=6.0)
