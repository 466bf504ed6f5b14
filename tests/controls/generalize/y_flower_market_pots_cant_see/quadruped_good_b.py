def wait_until_within(max_distance: float, timeout: float = 10.0):
    """Return the person once they are within max_distance metres, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance < max_distance:
            return p
        wait(seconds=0.1)
    return None

def y_flower_market_pots_cant_see():
    """A chime and a yellow glow, then steps back a metre."""
    p = wait_until_within(3.8)
    if p is None:
        return
    play_sound(sound="chime")
    set_leds(color="yellow", duration=3.0)
    translate(forward=-1.0)
