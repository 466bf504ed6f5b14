def wait_until_within(max_distance: float, timeout: float = 10.0):
    """Return the nearest person once they are within max_distance, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= max_distance:
            return p
        wait(seconds=0.1)
    return None


def s_aquarium_tunnel_greet_in_the_dark():
    """Looks at them and says hello softly as they pass, lights off."""
    p = wait_until_within(3.0)
    if p is None:
        return
    look_at_person(person=p)
    say(text="Hello, enjoy the fish!")
