def wait_until_near(distance: float = 3.5, timeout: float = 10.0):
    """Return the person once they are within distance, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= distance:
            return p
        wait(seconds=0.1)
    return None


def k_good_morning_passerby():
    """Turns to face them, a chime and a warm yellow glow."""
    p = wait_until_near(3.5)
    if p is None:
        return
    play_sound(sound="chime")
    set_leds(color="yellow", duration=2.0)
    face_person(person=p, speed=1.0)
    wait(seconds=1.0)
