def wait_until_walking(timeout: float = 10.0):
    """Return the person once they have set off walking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None

def u_playground_shy_boy_wanders_off():
    """Waves its paw as soon as he moves off (wrong: he's still close by)."""
    p = wait_until_walking()
    if p is None:
        return
    wave_front_leg(leg="right", times=2)
