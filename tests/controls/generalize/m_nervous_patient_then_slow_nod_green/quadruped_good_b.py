def wait_until_finished(timeout: float = 25.0):
    """Return once the person has spoken and then been quiet for 2.5 s (or after timeout)."""
    heard, quiet = False, 0.0
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is None:
            return
        if p.speaking:
            heard, quiet = True, 0.0
        else:
            quiet += 0.1
        if heard and quiet >= 2.5:
            return
        wait(seconds=0.1)


def m_nervous_patient_then_slow_nod_green():
    """Faces them, waits for the end, a slow nod held at the bottom, then a timed green glow."""
    p = nearest_person()
    if p is not None:
        face_person(person=p, speed=0.5)
    wait_until_finished()
    set_body_pose(pitch=0.25, height=-0.05, speed_scale=0.4)
    wait(seconds=0.6)
    stand(speed_scale=0.4)
    set_leds(color="green", brightness=0.6, duration=2.0)
    wait(seconds=2.2)
