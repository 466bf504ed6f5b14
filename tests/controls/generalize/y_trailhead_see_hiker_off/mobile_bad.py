def wait_until_walking(timeout: float = 10.0):
    """Return the person once they have set off walking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None

def y_trailhead_see_hiker_off():
    """Follows the hiker all the way, then says goodbye (wrong: more than a couple of metres)."""
    p = wait_until_walking()
    if p is None:
        return
    navigate_to_person(person=p, distance=1.2, timeout=15.0)
    say(text="Goodbye!")
