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
    """Waits until they have finished, then a soft green light and a slow nod, and a few calm words."""
    p = nearest_person()
    if p is not None:
        look_at_person(person=p)
    wait_until_finished()
    set_light(color="green", brightness=0.5)
    tilt_head(angle=0.35, speed=0.4)
    tilt_head(angle=0.0, speed=0.4)
    say(text="You'll be in good hands tomorrow.")
    wait(seconds=1.0)
