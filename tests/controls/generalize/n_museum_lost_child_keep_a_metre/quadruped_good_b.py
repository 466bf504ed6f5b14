def wait_until_stopped(timeout: float = 15.0):
    """Return the person once they have come up and stopped within 2.5 m, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= 2.5 and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def n_museum_lost_child_keep_a_metre():
    """Sits down to look less big, then a slow paw wave and a happy sound."""
    p = wait_until_stopped()
    if p is None:
        return
    sit(speed_scale=0.4)
    wave_front_leg(leg="left", times=2)
    play_sound(sound="happy")
    wait(seconds=1.5)
