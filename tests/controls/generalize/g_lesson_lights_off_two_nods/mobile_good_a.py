def g_lesson_lights_off_two_nods():
    """Look at them and wait for a question, then two nods; the light stays off."""
    lights_off()
    for i in range(300):
        p = nearest_person()
        if p is not None:
            look_at_person(person=p, speed=2.0)
            if "?" in p.last_said and not p.speaking:
                break
        wait(seconds=0.1)
    for i in range(2):
        tilt_head(angle=0.2, speed=1.5)
        look_at_person(person=p, speed=1.5)
