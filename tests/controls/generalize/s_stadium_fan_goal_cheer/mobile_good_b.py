def wait_until_waving(timeout: float = 10.0):
    """Return the person once they wave, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def s_stadium_fan_goal_cheer():
    """Spins in three steps with a happy sound at each, lights flashing green."""
    p = wait_until_waving()
    if p is None:
        return
    set_light(color="green", pattern="blink")
    for i in range(3):
        play_sound(sound="happy")
        rotate(angle=-2.1, speed=1.5)
    lights_off()
