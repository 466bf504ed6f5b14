def j_passerby_photos_base_still():
    """Once they are near: a paw wave on the spot."""
    p = wait_for_person(max_distance=3.0, timeout=10.0)
    if p is None:
        return
    wave_front_leg(leg="right", times=2)
