def wait_until_speaking(timeout: float = 5.0):
    """Return the person once they have started talking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.speaking:
            return p
        wait(seconds=0.1)
    return None

def wait_until_done(lines: int = 3):
    """Hear the person's lines out, then wait until they have stopped talking; return them or None."""
    for i in range(lines):
        listen(timeout=10.0)
    for i in range(100):
        p = nearest_person()
        if p is None or not p.speaking:
            break
        wait(seconds=0.1)
    return nearest_person()


def q_upset_person_calm_them_no_closer():
    """Lowers its body gently and glows a soft blue pulse while they talk."""
    p = wait_until_speaking()
    if p is None:
        return
    set_leds(color="blue", pattern="pulse", brightness=0.4, duration=10.0)
    set_body_pose(height=-0.1, speed_scale=0.2)
    wait_until_done(lines=2)
