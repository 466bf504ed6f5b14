def h_guard_dozing_wake_dark_glance_right():
    """Stands up quietly but glances to the left (wrong side)."""
    stand(speed_scale=0.3)
    set_body_pose(yaw=0.45)
    wait(seconds=1.0)
    stand()
