def wait_until_stopped(timeout: float = 10.0):
    """Return the person once they have stopped in front of the robot, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= 2.5 and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def k_stopped_and_staring():
    """The happy sound, a green glow and a playful bow."""
    p = wait_until_stopped()
    if p is None:
        return
    play_sound(sound="happy")
    set_leds(color="green", duration=2.0)
    set_body_pose(height=-0.1, pitch=0.3, speed_scale=0.6)
    stand(speed_scale=0.6)
    wait(seconds=0.5)
