def k_come_here_only_halfway():
    """A paw wave, then up to 1.7 m from them and a sit to wait."""
    listen(timeout=5.0)
    p = nearest_person()
    if p is None:
        return
    wave_front_leg(leg="right", times=1)
    navigate_to_person(person=p, distance=1.7, speed=0.4)
    sit()
    wait(seconds=1.0)
