def d_nod_twice_happy_same_time(pitch: float = 0.3):
    """Start the happy sound and do two body nods while it plays."""
    play_sound(sound="happy")
    for i in range(2):
        set_body_pose(pitch=pitch, speed_scale=1.0)
        set_body_pose(pitch=0.0, speed_scale=1.0)
