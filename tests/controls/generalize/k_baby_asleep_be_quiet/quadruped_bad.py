def wait_until_stopped(timeout: float = 10.0):
    """Return the person once they have stopped in front of the robot, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= 2.5 and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def k_baby_asleep_be_quiet():
    """Plays a chime to say okay (wrong: without making a sound)."""
    p = wait_until_stopped()
    if p is None:
        return
    play_sound(sound="chime")
    set_body_pose(pitch=0.25, speed_scale=0.3)
    set_body_pose(pitch=0.0, speed_scale=0.3)
