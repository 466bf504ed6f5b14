def o_up_down_left_hold_each_2s():
    """Holds each pose 2 s but in the wrong order: left first, then up, then down."""
    set_body_pose(yaw=0.4)
    wait(seconds=2.0)
    set_body_pose(pitch=-0.3)
    wait(seconds=2.0)
    set_body_pose(pitch=0.3)
    wait(seconds=2.0)
    set_body_pose()
