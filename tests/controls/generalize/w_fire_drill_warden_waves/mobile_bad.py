def wait_until_waving(timeout: float = 10.0):
    """Return the person once they are waving, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None

def w_fire_drill_warden_waves():
    """Plays the alert sound three times (wrong: twice was asked for)."""
    p = wait_until_waving()
    if p is None:
        return
    for i in range(3):
        play_sound(sound="alert")
        wait(seconds=0.8)
