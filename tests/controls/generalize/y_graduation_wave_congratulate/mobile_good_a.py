def wait_until_waving(timeout: float = 10.0):
    """Return the person once they are waving, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None

def y_graduation_wave_congratulate():
    """Looks at the graduate and congratulates her."""
    p = wait_until_waving()
    if p is None:
        return
    look_at_person(person=p)
    say(text="Congratulations on your graduation!")
