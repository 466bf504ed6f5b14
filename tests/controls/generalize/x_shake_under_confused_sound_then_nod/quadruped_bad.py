def x_shake_under_confused_sound_then_nod():
    """Nods before shaking."""
    set_body_pose(pitch=0.3)
    stand()
    play_sound(sound="confused")
    set_body_pose(yaw=0.4, speed_scale=1.0)
    set_body_pose(yaw=-0.4, speed_scale=1.0)
    set_body_pose(yaw=0.0, speed_scale=1.0)
