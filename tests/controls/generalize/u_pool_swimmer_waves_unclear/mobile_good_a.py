def wait_until_waving(timeout: float = 10.0):
    """Return the person once they are waving, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None

def u_pool_swimmer_waves_unclear():
    """Looks at the swimmer as they wave and asks whether they need help."""
    p = wait_until_waving()
    if p is None:
        return
    look_at_person(person=p)
    say(text="Are you all right? Do you need any help?")
    wait(seconds=1.0)
