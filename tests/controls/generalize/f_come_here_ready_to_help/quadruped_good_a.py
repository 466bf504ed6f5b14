def f_come_here_ready_to_help():
    """When they call, walk to them and wave a paw once there."""
    listen(timeout=5.0)
    p = nearest_person()
    if p is None:
        return
    navigate_to_person(person=p, distance=1.0, speed=0.5, timeout=15.0)
    wave_front_leg(leg="right", times=2)
