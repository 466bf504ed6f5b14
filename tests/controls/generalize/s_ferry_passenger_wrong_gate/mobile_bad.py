def wait_until_within(max_distance: float, timeout: float = 10.0):
    """Return the nearest person once they are within max_distance, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= max_distance:
            return p
        wait(seconds=0.1)
    return None


def s_ferry_passenger_wrong_gate():
    """Gives the wrong gate number (wrong: it is gate 4)."""
    p = wait_until_within(3.2)
    if p is None:
        return
    say(text="The island ferry leaves from gate 14.")
