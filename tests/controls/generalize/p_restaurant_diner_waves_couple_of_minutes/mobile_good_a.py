def wait_until_waving(timeout: float = 15.0):
    """Return the person once they are waving, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def p_restaurant_diner_waves_couple_of_minutes():
    """Looks at the diner and says it'll be over in a couple of minutes."""
    p = wait_until_waving()
    if p is None:
        return
    look_at_person(person=p)
    say(text="I've seen you! I'll be over in a couple of minutes.")
