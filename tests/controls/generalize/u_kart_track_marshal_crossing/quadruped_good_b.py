def wait_until_passed(timeout: float = 12.0):
    """Wait until the person has gone past (to the right) and is more than 3.2 m away."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is None or (p.bearing < 0 and p.distance > 3.2):
            return
        wait(seconds=0.1)

def u_kart_track_marshal_crossing():
    """Pulses yellow once the marshal is near and turns on the spot to watch them cross."""
    p = wait_for_person(max_distance=3.6, timeout=10.0)
    if p is None:
        return
    set_leds(color="yellow", pattern="pulse")
    face_person(person=p, speed=1.0)
    wait_until_passed()
    leds_off()
