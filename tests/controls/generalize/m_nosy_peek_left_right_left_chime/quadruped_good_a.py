def m_nosy_peek_left_right_left_chime():
    """Body twisted left, right, left, then level again, then a chime."""
    for yaw in [0.45, -0.45, 0.45]:
        set_body_pose(yaw=yaw)
        wait(seconds=0.4)
    set_body_pose()
    play_sound(sound="chime")
    wait(seconds=1.0)
