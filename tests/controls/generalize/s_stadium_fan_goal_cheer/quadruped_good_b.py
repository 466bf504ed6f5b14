def wait_until_waving(timeout: float = 10.0):
    """Return the person once they wave, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def s_stadium_fan_goal_cheer():
    """Three happy sounds with a paw wave, then a spin the other way."""
    p = wait_until_waving()
    if p is None:
        return
    for i in range(3):
        play_sound(sound="happy")
        wave_front_leg(leg="right", times=1)
    rotate(angle=-6.28, speed=1.2)
