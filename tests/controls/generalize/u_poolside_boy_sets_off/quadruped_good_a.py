def wait_until_walking(timeout: float = 10.0):
    """Return the person once they have set off walking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None

def u_poolside_boy_sets_off():
    """Plays the alert sound as soon as he sets off, a warning he can hear."""
    p = wait_until_walking()
    if p is None:
        return
    play_sound(sound="alert")
    wait(seconds=1.0)
