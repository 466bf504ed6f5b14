def wait_until_stopped(timeout: float = 15.0):
    """Return the person once they have stopped within 2.5 m, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance < 2.5:
            return p
        wait(seconds=0.1)
    return None


def m_hide_and_seek_turn_your_back():
    """Once the child has stopped, a half turn to the right and a six-second wait."""
    p = wait_until_stopped()
    rotate(angle=-math.pi, speed=1.2)
    wait(seconds=6.0)
