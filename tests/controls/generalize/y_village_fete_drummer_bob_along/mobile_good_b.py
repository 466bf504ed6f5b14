def wait_until_within(max_distance: float, timeout: float = 10.0):
    """Return the person once they are within max_distance metres, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance < max_distance:
            return p
        wait(seconds=0.1)
    return None

def y_village_fete_drummer_bob_along():
    """Looks at the drummer and bobs its head in time, with a happy sound."""
    p = wait_until_within(3.3)
    if p is None:
        return
    look_at_person(person=p, speed=2.5)
    play_sound(sound="happy")
    for i in range(3):
        tilt_head(angle=0.2, speed=2.5)
        tilt_head(angle=-0.05, speed=2.5)
    tilt_head(angle=0.0)
