def i_upset_talker_no_lights_no_cheer():
    """Eye contact, a slow nod after each of their lines, and the sad sound once they have finished."""
    p = nearest_person()
    if p is not None:
        look_at_person(person=p, speed=0.8)
    for i in range(3):
        listen(timeout=8.0)
        tilt_head(angle=0.1, speed=0.5)
        if p is not None:
            look_at_person(person=p, speed=0.5)
    for i in range(60):
        q = nearest_person()
        if q is None or not q.speaking:
            break
        wait(seconds=0.1)
    wait(seconds=1.0)
    play_sound(sound="sad")
    wait(seconds=1.5)
