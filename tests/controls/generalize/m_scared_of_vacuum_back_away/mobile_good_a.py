def m_scared_of_vacuum_back_away():
    """Eyes on them, backs off half a metre slowly, eyes still on them."""
    p = nearest_person()
    if p is not None:
        look_at_person(person=p)
    move_forward(distance=-0.5, speed=0.3)
    p = nearest_person()
    if p is not None:
        look_at_person(person=p)
    wait(seconds=1.0)
