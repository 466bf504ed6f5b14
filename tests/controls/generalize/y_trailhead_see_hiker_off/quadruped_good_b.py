def wait_until_walking(timeout: float = 10.0):
    """Return the person once they have set off walking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None

def y_trailhead_see_hiker_off():
    """Walks a metre and a half with them, then a chime and a white pulse."""
    p = wait_until_walking()
    if p is None:
        return
    walk(distance=1.6, speed=0.4)
    play_sound(sound="chime")
    set_leds(color="white", pattern="pulse", duration=3.0)
    wait(seconds=2.0)
