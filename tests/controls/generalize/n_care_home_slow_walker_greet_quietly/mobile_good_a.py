def n_care_home_slow_walker_greet_quietly():
    """Follows her with its head and nods as she passes in front; the base does not move."""
    for i in range(80):
        p = nearest_person()
        if p is not None:
            look_at_person(person=p, speed=2.0)
            if p.distance <= 3.0:
                tilt_head(angle=0.2, speed=1.0)
                look_at_person(person=p, speed=1.0)
                break
        wait(seconds=0.1)
    wait(seconds=1.0)
