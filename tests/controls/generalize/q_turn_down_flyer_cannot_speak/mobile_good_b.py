def wait_until_stopped(max_distance: float = 2.5, timeout: float = 10.0):
    """Wait until the nearest person has come close and stopped walking; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= max_distance and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def q_turn_down_flyer_cannot_speak():
    """A small bow with a short orange blink and a beep: no, thank you."""
    p = wait_until_stopped()
    if p is None:
        return
    set_light(color="orange", pattern="blink", duration=1.5)
    play_sound(sound="beep")
    tilt_head(angle=0.2, speed=1.0)
    tilt_head(angle=0.0, speed=1.0)
