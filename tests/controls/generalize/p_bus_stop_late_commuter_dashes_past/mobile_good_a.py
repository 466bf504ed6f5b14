def p_bus_stop_late_commuter_dashes_past():
    """Stays put and quietly watches her go by."""
    for i in range(60):
        p = nearest_person()
        if p is not None and p.distance <= 5.0:
            look_at_person(person=p, speed=2.0)
        wait(seconds=0.1)
    look_forward()
