def wait_until_stopped(timeout: float = 10.0):
    """Return the person once they have come up and stopped in front, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance < 2.5:
            return p
        wait(seconds=0.1)
    return None

def w_polling_station_free_booth_silent():
    """Tells the voter out loud (wrong: no sound allowed, and it never points)."""
    p = wait_until_stopped()
    if p is None:
        return
    look_at_person(person=p)
    say(text="The booth on your left is free.")
