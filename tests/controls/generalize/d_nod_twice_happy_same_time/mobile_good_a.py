def d_nod_twice_happy_same_time(depth: float = 0.3):
    """Start the happy sound and nod twice while it plays."""
    play_sound(sound="happy")
    for i in range(2):
        tilt_head(angle=depth, speed=1.5)
        tilt_head(angle=0.0, speed=1.5)
