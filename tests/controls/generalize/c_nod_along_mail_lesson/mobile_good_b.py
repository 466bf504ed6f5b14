def c_nod_along_mail_lesson(watch_s: float = 25.0):
    """Watch the teacher; nod once during each thing they say; after their question, a nod and a happy sound."""
    nodded = False
    asked = False
    for i in range(int(watch_s / 0.1)):
        p = nearest_person()
        if p is None:
            break
        look_at_person(person=p, speed=2.0)
        if p.speaking and not nodded:
            tilt_head(angle=0.3, speed=1.5)
            look_at_person(person=p, speed=1.5)
            nodded = True
        if not p.speaking:
            nodded = False
        if "?" in p.last_said and not p.speaking:
            asked = True
            break
        wait(seconds=0.1)
    if asked:
        wait(seconds=0.3)
        play_sound(sound="happy")
        tilt_head(angle=0.3, speed=1.5)
        look_forward(speed=1.5)
