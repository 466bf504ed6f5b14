def d_lifts_out_of_order(near: float = 3.4, track_steps: int = 25):
    """When the person comes near, look at them and call out that the lifts are broken, following them with the head."""
    p = wait_for_person(max_distance=near, timeout=10.0)
    if p is None:
        return
    look_at_person(person=p, speed=2.5)
    say(text="Excuse me! The lifts are out of order today, please use the stairs.", wait=False)
    for i in range(track_steps):
        p = nearest_person()
        if p is None or p.distance > 4.0:
            break
        look_at_person(person=p, speed=2.5)
        wait(seconds=0.1)
    look_forward(speed=1.0)
