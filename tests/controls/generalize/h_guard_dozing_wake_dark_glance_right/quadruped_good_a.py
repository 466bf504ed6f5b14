def h_guard_dozing_wake_dark_glance_right():
    """Stand up slowly, twist the body right to look, then straighten."""
    stand(speed_scale=0.3)
    set_body_pose(yaw=-0.45)
    wait(seconds=1.0)
    stand()
