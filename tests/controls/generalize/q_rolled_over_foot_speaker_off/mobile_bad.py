def wait_until_stopped(max_distance: float = 2.5, timeout: float = 10.0):
    """Wait until the nearest person has come close and stopped walking; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= max_distance and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def q_rolled_over_foot_speaker_off():
    """Says sorry out loud (wrong: its speaker is off)."""
    p = wait_until_stopped()
    if p is None:
        return
    look_at_person(person=p)
    say(text="I'm so sorry about your foot!")
    tilt_head(angle=0.4)
    look_forward()
