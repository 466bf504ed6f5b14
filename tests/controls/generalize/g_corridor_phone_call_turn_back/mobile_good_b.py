def g_corridor_phone_call_turn_back():
    """Glance at them, then turn round slowly to the right and head back to behind the start point."""
    p = nearest_person()
    if p is not None:
        look_at_person(person=p)
        wait(seconds=1.0)
    look_forward()
    rotate(angle=-math.pi, speed=0.8)
    navigate_to(x=-1.5, y=0.0, speed=0.4)
