def j_dozing_colleague_glance_left():
    """A slow body twist to the left, held, then back."""
    set_body_pose(yaw=0.45, speed_scale=0.3)
    wait(seconds=2.0)
    stand(speed_scale=0.3)
    wait(seconds=2.0)
