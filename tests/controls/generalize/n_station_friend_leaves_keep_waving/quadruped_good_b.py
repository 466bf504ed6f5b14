def wait_until_walking(timeout: float = 15.0):
    """Return the person once they start walking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None


def n_station_friend_leaves_keep_waving():
    """Turns to keep them in view and flashes pink, then waves a paw, several times as they go."""
    p = wait_until_walking()
    for i in range(3):
        p = nearest_person()
        if p is not None:
            face_person(person=p)
        set_leds(color="pink", duration=0.5)
        wave_front_leg(leg="left", times=1)
        wait(seconds=1.0)
