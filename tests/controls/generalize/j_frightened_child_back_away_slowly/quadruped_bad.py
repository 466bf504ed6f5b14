def wait_until_stopped(timeout: float = 15.0):
    """Return the person once they have stopped within 2.5 m, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance < 2.5:
            return p
        wait(seconds=0.1)
    return None


def j_frightened_child_back_away_slowly():
    """Backs away slowly but plays the sad sound (wrong: stay quiet)."""
    p = wait_until_stopped()
    if p is None:
        return
    play_sound(sound="sad")
    walk(distance=-0.5, speed=0.2)
