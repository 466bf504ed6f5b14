def wait_until_passed(timeout: float = 12.0):
    """Wait until the person has gone past (to the right) and is more than 3.6 m away."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is None or (p.bearing < 0 and p.distance > 3.6):
            return
        wait(seconds=0.1)

def w_bike_shop_flat_tyre_warning():
    """Beeps only once the cyclist has gone by (wrong: too late)."""
    wait_until_passed()
    play_sound(sound="beep")
