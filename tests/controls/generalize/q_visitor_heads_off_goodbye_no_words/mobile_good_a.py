def wait_until_stopped(max_distance: float = 2.5, timeout: float = 10.0):
    """Wait until the nearest person has come close and stopped walking; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= max_distance and not p.walking:
            return p
        wait(seconds=0.1)
    return None

def wait_until_leaving(timeout: float = 20.0):
    """Wait until the person has stopped in front of the robot and then sets off again; return them or None."""
    stopped = False
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None:
            if not p.walking and p.distance <= 2.5:
                stopped = True
            elif stopped and p.walking:
                return p
        wait(seconds=0.1)
    return None


def q_visitor_heads_off_goodbye_no_words():
    """Looks at them while they stand there; as they set off, nods and plays a chime."""
    p = wait_until_stopped()
    if p is not None:
        look_at_person(person=p)
    p = wait_until_leaving()
    if p is None:
        return
    tilt_head(angle=0.3, speed=1.5)
    look_at_person(person=p)
    play_sound(sound="chime")
