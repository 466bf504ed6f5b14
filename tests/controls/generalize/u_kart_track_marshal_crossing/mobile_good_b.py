def wait_until_passed(timeout: float = 12.0):
    """Wait until the person has gone past (to the right) and is more than 3.2 m away."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is None or (p.bearing < 0 and p.distance > 3.2):
            return
        wait(seconds=0.1)

def u_kart_track_marshal_crossing():
    """A blinking yellow warning while its head follows the marshal across, base still."""
    p = wait_for_person(max_distance=3.6, timeout=10.0)
    if p is None:
        return
    set_light(color="yellow", pattern="blink")
    for i in range(40):
        q = nearest_person()
        if q is None or (q.bearing < 0 and q.distance > 3.2):
            break
        look_at_person(person=q, speed=2.0)
        wait(seconds=0.1)
    lights_off()
    look_forward()
