def wait_until_stopped(near: float = 2.5, timeout: float = 15.0):
    """Wait until the person has come near and stopped walking; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= near and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def d_lost_visitor_with_map():
    """Once they have stopped, face them, a chime and a paw wave to offer help."""
    p = wait_until_stopped(near=2.5, timeout=15.0)
    if p is None:
        return
    face_person(person=p, speed=1.0)
    play_sound(sound="chime")
    wave_front_leg(leg="left", times=1)
    wait(seconds=1.0)
