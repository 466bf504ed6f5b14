def d_nod_twice_happy_same_time(depth: float = 0.3):
    """Two nods, then the happy sound (wrong: one after the other, not together)."""
    for i in range(2):
        tilt_head(angle=depth, speed=1.0)
        tilt_head(angle=0.0, speed=1.0)
    play_sound(sound="happy")
