def wait_until_within(max_distance: float, timeout: float = 10.0):
    """Return the nearest person once they are within max_distance, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= max_distance:
            return p
        wait(seconds=0.1)
    return None


def s_bank_customer_no_rush():
    """Faces them, a calm green glow and reassuring words, then waits."""
    p = wait_until_within(2.4)
    if p is None:
        return
    face_person(person=p)
    set_light(color="green", brightness=0.5, duration=5.0)
    say(text="Don't worry, whenever you're ready.")
    wait(seconds=4.0)
