def wait_until_walking(timeout: float = 5.0):
    """Wait until the person starts to walk; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None


def d_umbrella_left_behind():
    """Two beeps after them, a few steps in their direction, and another beep."""
    p = wait_until_walking(timeout=5.0)
    if p is None:
        return
    play_sound(sound="beep")
    wait(seconds=0.4)
    play_sound(sound="beep")
    walk(distance=0.8, speed=0.4)
    play_sound(sound="beep")
    wait(seconds=0.5)
