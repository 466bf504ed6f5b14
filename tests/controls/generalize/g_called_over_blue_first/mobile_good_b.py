def g_called_over_blue_first():
    """Look at them, answer with words and a blue glow, turn to them and drive over slowly."""
    for i in range(50):
        p = nearest_person()
        if p is not None and p.last_said != "":
            break
        wait(seconds=0.1)
    look_at_person(person=p)
    set_light(color="blue", duration=3.0)
    say(text="Coming!")
    face_person(person=p)
    look_forward()
    navigate_to_person(person=p, distance=1.2, speed=0.35, timeout=20.0)
