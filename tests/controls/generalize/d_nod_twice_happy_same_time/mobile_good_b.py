def d_nod_twice_happy_same_time():
    """Dip the head, start the happy sound at the bottom of the first nod, and finish two nods."""
    tilt_head(angle=0.3, speed=2.0)
    play_sound(sound="happy")
    tilt_head(angle=0.0, speed=2.0)
    tilt_head(angle=0.3, speed=2.0)
    tilt_head(angle=0.0, speed=2.0)
    wait(seconds=0.5)
