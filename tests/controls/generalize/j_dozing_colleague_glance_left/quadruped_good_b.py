def j_dozing_colleague_glance_left():
    """A glance left, then it lies down quietly to keep still."""
    set_body_pose(yaw=0.4, pitch=0.1, speed_scale=0.3)
    wait(seconds=2.5)
    lie_down(speed_scale=0.3)
    wait(seconds=2.0)
