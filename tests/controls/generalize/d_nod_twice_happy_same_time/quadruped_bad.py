def d_nod_twice_happy_same_time(pitch: float = 0.3):
    """Two body nods, then the happy sound (wrong: one after the other, not together)."""
    for i in range(2):
        set_body_pose(pitch=pitch, speed_scale=0.8)
        set_body_pose(pitch=0.0, speed_scale=0.8)
    play_sound(sound="happy")
