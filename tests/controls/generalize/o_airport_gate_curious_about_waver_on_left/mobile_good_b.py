def o_airport_gate_curious_about_waver_on_left():
    """Once they wave: turns on the spot to face them, looks at them and pulses cyan while it watches."""
    p = None
    for i in range(80):
        p = nearest_person()
        if p is not None and p.waving:
            break
        wait(seconds=0.1)
    if p is None:
        return
    face_person(person=p, speed=1.2)
    look_at_person(person=p)
    set_light(color="cyan", pattern="pulse", duration=2.5)
    for i in range(12):
        p = nearest_person()
        if p is not None:
            look_at_person(person=p, speed=2.0)
        wait(seconds=0.1)
