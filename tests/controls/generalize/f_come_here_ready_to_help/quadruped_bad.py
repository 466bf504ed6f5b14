def f_come_here_ready_to_help():
    """Waves from where it is, then walks over and does nothing there (wrong: not once it is there)."""
    listen(timeout=5.0)
    p = nearest_person()
    if p is None:
        return
    wave_front_leg(leg="right", times=2)
    navigate_to_person(person=p, distance=1.0, speed=0.5, timeout=15.0)
