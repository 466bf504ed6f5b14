def o_airport_gate_curious_about_waver_on_left():
    """Walks over to the traveller for a closer look (wrong: it must not leave its spot)."""
    p = None
    for i in range(80):
        p = nearest_person()
        if p is not None and p.waving:
            break
        wait(seconds=0.1)
    if p is None:
        return
    navigate_to_person(person=p, distance=1.2, timeout=4.0)
