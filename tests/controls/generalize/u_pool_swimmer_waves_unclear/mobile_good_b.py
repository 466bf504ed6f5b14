def wait_until_waving(timeout: float = 10.0):
    """Return the person once they are waving, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None

def u_pool_swimmer_waves_unclear():
    """Turns to face the swimmer, then asks whether everything is okay."""
    p = wait_until_waving()
    if p is None:
        return
    face_person(person=p)
    say(text="Hello! Is everything okay over there?")
