def wait_until_stopped(max_distance: float = 2.5, timeout: float = 10.0):
    """Wait until the nearest person has come close and stopped walking; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= max_distance and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def q_rolled_over_foot_speaker_off():
    """Faces them and sits down sheepishly for a moment before standing."""
    p = wait_until_stopped()
    if p is None:
        return
    face_person(person=p)
    sit(speed_scale=0.6)
    wait(seconds=1.5)
    stand()
