def wait_until_stopped(timeout: float = 10.0):
    """Return the person once they have walked up and stopped within 2.5 m, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance <= 2.5:
            return p
        wait(seconds=0.1)
    return None


def i_good_news_celebrate_stay():
    """A flashing yellow, a happy spin on the spot, and eyes back on her."""
    p = wait_until_stopped()
    if p is None:
        return
    set_light(color="yellow", pattern="blink", duration=3.0)
    play_sound(sound="happy")
    rotate(angle=2 * math.pi, speed=1.5)
    p = nearest_person()
    if p is not None:
        face_person(person=p)
        look_at_person(person=p)
    wait(seconds=1.5)
