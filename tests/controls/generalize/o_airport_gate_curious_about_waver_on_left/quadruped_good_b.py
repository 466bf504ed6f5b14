def o_airport_gate_curious_about_waver_on_left():
    """Once they wave: turns on the spot to face them and lifts a paw inquisitively."""
    p = None
    for i in range(80):
        p = nearest_person()
        if p is not None and p.waving:
            break
        wait(seconds=0.1)
    if p is None:
        return
    face_person(person=p, speed=1.2)
    raise_front_leg(leg="left", height=0.15)
    wait(seconds=2.0)
    lower_front_leg(leg="left")
