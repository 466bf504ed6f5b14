def wait_until_passed(timeout: float = 12.0):
    """Wait until the person has gone past (to the right) and is more than 3.2 m away."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is None or (p.bearing < 0 and p.distance > 3.2):
            return
        wait(seconds=0.1)

def u_marathon_runner_goes_past():
    """Turns on the spot to watch the runner, flashing pink to cheer them on."""
    p = wait_for_person(max_distance=3.4, timeout=10.0)
    if p is None:
        return
    set_leds(color="pink", pattern="blink", duration=3.0)
    face_person(person=p, speed=1.2)
    wait_until_passed()
    leds_off()
