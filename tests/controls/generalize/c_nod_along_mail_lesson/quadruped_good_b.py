def c_nod_along_mail_lesson(watch_s: float = 25.0):
    """Turn to follow the teacher, nod while each line is spoken, and answer with green LEDs and a nod."""
    nodded = False
    for i in range(int(watch_s / 0.1)):
        p = nearest_person()
        if p is None:
            break
        face_person(person=p, speed=1.2)
        if p.speaking and not nodded:
            set_body_pose(pitch=0.3, speed_scale=0.9)
            set_body_pose(pitch=0.0, speed_scale=0.9)
            nodded = True
        if not p.speaking:
            nodded = False
        if "?" in p.last_said and not p.speaking:
            break
        wait(seconds=0.1)
    set_leds(color="green", pattern="solid", duration=2.0)
    set_body_pose(pitch=0.3, speed_scale=0.9)
    stand(speed_scale=0.9)
