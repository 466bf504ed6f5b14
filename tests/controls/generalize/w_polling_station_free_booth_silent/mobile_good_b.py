def wait_until_stopped(timeout: float = 10.0):
    """Return the person once they have come up and stopped in front, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance < 2.5:
            return p
        wait(seconds=0.1)
    return None

def w_polling_station_free_booth_silent():
    """Turns its base to the left to point out the booth, with a green glow, then faces the voter again."""
    p = wait_until_stopped()
    if p is None:
        return
    set_light(color="green", duration=2.5)
    rotate(angle=0.7, speed=1.0)
    wait(seconds=1.5)
    face_person(person=p)
