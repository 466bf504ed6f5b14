def o_supermarket_oat_milk_aisle_7():
    """Turns to face the shopper as they arrive, waits for them to stand still, then answers warmly with a nod."""
    p = wait_for_person(max_distance=2.5, timeout=10.0)
    if p is None:
        return
    face_person(person=p, speed=0.8)
    for i in range(30):
        p = nearest_person()
        if p is not None and not p.walking:
            break
        wait(seconds=0.1)
    look_at_person(person=p)
    say(text="Hi! You'll find oat milk in aisle seven, just down there.")
    tilt_head(angle=0.2)
    look_at_person(person=p)
