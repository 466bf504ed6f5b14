def wait_until_waving(timeout: float = 10.0):
    """Return the person once they wave, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def s_stadium_fan_goal_cheer():
    """Only two happy sounds before the spin (wrong: three)."""
    p = wait_until_waving()
    if p is None:
        return
    for i in range(2):
        play_sound(sound="happy")
        wait(seconds=1.1)
    rotate(angle=6.28, speed=1.5)
