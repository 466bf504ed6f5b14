def q_stroller_catches_your_eye_cant_talk():
    """Waves a paw twice when they come near."""
    p = wait_for_person(max_distance=3.0, timeout=10.0)
    if p is None:
        return
    wave_front_leg(leg="left", times=2)
