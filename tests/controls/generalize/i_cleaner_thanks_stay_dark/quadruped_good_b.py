def wait_until_stopped(timeout: float = 10.0):
    """Return the person once they have walked up and stopped within 2.5 m, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance <= 2.5:
            return p
        wait(seconds=0.1)
    return None


def i_cleaner_thanks_stay_dark():
    """Turns on the spot to face them and plays a chime, then a slow nod."""
    p = wait_until_stopped()
    if p is None:
        return
    face_person(person=p, speed=0.6)
    play_sound(sound="chime")
    set_body_pose(pitch=0.25, speed_scale=0.4)
    set_body_pose(pitch=0.0, speed_scale=0.4)
    wait(seconds=1.0)
