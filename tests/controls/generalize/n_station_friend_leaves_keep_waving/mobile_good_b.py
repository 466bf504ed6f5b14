def wait_until_walking(timeout: float = 15.0):
    """Return the person once they start walking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None


def n_station_friend_leaves_keep_waving():
    """Four separate white flashes as a waving goodbye, turning on the spot to face them."""
    p = wait_until_walking()
    for i in range(4):
        p = nearest_person()
        if p is not None:
            face_person(person=p)
        set_light(color="white", duration=0.5)
        wait(seconds=1.5)
