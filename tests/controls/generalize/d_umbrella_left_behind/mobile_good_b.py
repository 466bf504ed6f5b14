def wait_until_walking(timeout: float = 5.0):
    """Wait until the person starts to walk; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None


def d_umbrella_left_behind():
    """An alert sound to make them turn, then tell them, glancing down at the umbrella."""
    p = wait_until_walking(timeout=5.0)
    if p is None:
        return
    play_sound(sound="alert")
    look_at_person(person=p, speed=2.0)
    say(text="Excuse me, your umbrella is still here next to me.")
    tilt_head(angle=0.5, speed=1.0)
    wait(seconds=0.5)
    look_forward(speed=1.0)
