def o_classroom_test_whispered_come_here():
    """Hears the call and drives over in silence, stopping a metre away."""
    listen(timeout=5.0)
    p = nearest_person()
    if p is None:
        return
    navigate_to_person(person=p, distance=1.0)
