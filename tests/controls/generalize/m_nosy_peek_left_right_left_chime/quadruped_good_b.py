def m_nosy_peek_left_right_left_chime():
    """Brisker twists of 0.4 rad with the nose tipped up a little, stand, chime."""
    set_body_pose(yaw=0.4, pitch=-0.1, speed_scale=0.9)
    set_body_pose(yaw=-0.4, pitch=-0.1, speed_scale=0.9)
    set_body_pose(yaw=0.4, pitch=-0.1, speed_scale=0.9)
    stand()
    wait(seconds=0.3)
    play_sound(sound="chime")
    wait(seconds=0.5)
