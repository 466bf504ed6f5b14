def r_right_shoulder_chime():
    """A full twist to the right with a slight lean, the chime held there, then a level body."""
    set_body_pose(yaw=-0.5, roll=0.1, speed_scale=0.4)
    play_sound(sound="chime")
    wait(seconds=1.0)
    set_body_pose(yaw=0.0, roll=0.0, speed_scale=0.4)
