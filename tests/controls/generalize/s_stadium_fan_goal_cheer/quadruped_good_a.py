def wait_until_waving(timeout: float = 10.0):
    """Return the person once they wave, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def s_stadium_fan_goal_cheer():
    """A full spin while playing the happy sound three times."""
    p = wait_until_waving()
    if p is None:
        return
    for i in range(3):
        play_sound(sound="happy")
        rotate(angle=2.1, speed=1.2)
