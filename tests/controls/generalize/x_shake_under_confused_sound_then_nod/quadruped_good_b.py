def x_shake_under_confused_sound_then_nod():
    """Shake started first, the sound from the first swing, then a nod after a pause."""
    set_body_pose(yaw=0.35, speed_scale=0.9)
    play_sound(sound="confused")
    set_body_pose(yaw=-0.35, speed_scale=0.9)
    set_body_pose(yaw=0.0, speed_scale=0.9)
    wait(seconds=0.3)
    set_body_pose(pitch=0.3, speed_scale=0.8)
    set_body_pose(pitch=0.0, speed_scale=0.8)
