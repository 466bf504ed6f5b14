def wait_until_passed(timeout: float = 12.0):
    """Wait until the person has gone past (to the right) and is more than 3.2 m away."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is None or (p.bearing < 0 and p.distance > 3.2):
            return
        wait(seconds=0.1)

def u_kart_track_marshal_crossing():
    """Waits until the marshal has crossed and only then shows yellow (wrong: too late)."""
    wait_until_passed()
    set_leds(color="yellow", duration=2.0)
    wait(seconds=2.0)
