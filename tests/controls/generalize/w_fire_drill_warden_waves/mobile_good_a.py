def wait_until_waving(timeout: float = 10.0):
    """Return the person once they are waving, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None

def w_fire_drill_warden_waves():
    """When the warden waves, plays the alert sound twice."""
    p = wait_until_waving()
    if p is None:
        return
    play_sound(sound="alert")
    wait(seconds=1.0)
    play_sound(sound="alert")
    wait(seconds=1.0)
