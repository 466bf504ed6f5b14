def wait_until_away(metres: float, timeout: float = 20.0):
    """Return the person once they are at least ``metres`` away, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance >= metres:
            return p
        wait(seconds=0.1)
    return None

def u_playground_shy_boy_wanders_off():
    """Lets him get four metres away, then plays the happy sound as a goodbye."""
    p = wait_until_away(4.0)
    if p is None:
        return
    play_sound(sound="happy")
    wait(seconds=1.0)
