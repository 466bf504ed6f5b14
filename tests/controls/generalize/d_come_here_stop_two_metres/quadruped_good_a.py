def d_come_here_stop_two_metres(gap: float = 2.0):
    """Walk towards the caller and stop two metres from them."""
    p = nearest_person()
    if p is None:
        return
    navigate_to_person(person=p, distance=gap, speed=0.4, timeout=15.0)
