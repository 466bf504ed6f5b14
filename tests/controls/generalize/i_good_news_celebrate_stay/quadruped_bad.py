def wait_until_stopped(timeout: float = 10.0):
    """Return the person once they have walked up and stopped within 2.5 m, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance <= 2.5:
            return p
        wait(seconds=0.1)
    return None


def i_good_news_celebrate_stay():
    """Walks up to her to celebrate (wrong: it was not to leave its spot)."""
    p = wait_until_stopped()
    if p is None:
        return
    navigate_to_person(person=p, distance=0.9)
    play_sound(sound="happy")
    wave_front_leg(times=3)
