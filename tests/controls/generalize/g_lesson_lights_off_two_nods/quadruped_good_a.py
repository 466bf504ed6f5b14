def g_lesson_lights_off_two_nods():
    """Face them and wait for a question, then two body nods; the LEDs stay off."""
    leds_off()
    for i in range(300):
        p = nearest_person()
        if p is not None:
            face_person(person=p, speed=1.0)
            if "?" in p.last_said and not p.speaking:
                break
        wait(seconds=0.1)
    for i in range(2):
        set_body_pose(pitch=0.3)
        set_body_pose(pitch=0.0)
