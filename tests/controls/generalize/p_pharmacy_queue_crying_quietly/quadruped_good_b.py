def wait_until_stopped(timeout: float = 15.0):
    """Return the person once they have come up and stopped within 2.5 m, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= 2.5 and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def p_pharmacy_queue_crying_quietly():
    """Lowers itself gently and plays the sad sound softly."""
    p = wait_until_stopped()
    if p is None:
        return
    set_body_pose(height=-0.1, speed_scale=0.3)
    play_sound(sound="sad")
    set_leds(color="purple", brightness=0.25, duration=2.5)
    wait(seconds=2.5)
    stand(speed_scale=0.3)
