def wait_until_walking(timeout: float = 10.0):
    """Return the person once they have set off walking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None

def y_trailhead_see_hiker_off():
    """Once the hiker sets off, goes two metres with them, stops and says goodbye."""
    p = wait_until_walking()
    if p is None:
        return
    move_forward(distance=2.0, speed=0.5)
    say(text="Goodbye, enjoy your hike!")
