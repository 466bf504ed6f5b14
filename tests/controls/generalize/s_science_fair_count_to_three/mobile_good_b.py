def wait_until_within(max_distance: float, timeout: float = 10.0):
    """Return the nearest person once they are within max_distance, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= max_distance:
            return p
        wait(seconds=0.1)
    return None


def s_science_fair_count_to_three():
    """Counts with three beeps and a nod on each, then says it can count."""
    p = wait_until_within(2.5)
    if p is None:
        return
    for i in range(3):
        play_sound(sound="beep")
        tilt_head(angle=0.3, speed=2.0)
        tilt_head(angle=0.0, speed=2.0)
        wait(seconds=0.3)
    say(text="That is how far I can go!")
