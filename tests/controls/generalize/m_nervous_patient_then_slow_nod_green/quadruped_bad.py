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
    """Puts the green light on straight away, while they are still talking (wrong: after they finish)."""
    set_leds(color="green", brightness=0.4)
    wait_until_finished()
    set_body_pose(pitch=0.3, speed_scale=0.35)
    set_body_pose(pitch=0.0, speed_scale=0.35)
    wait(seconds=1.0)
