def wait_until_passed(timeout: float = 12.0):
    """Wait until the person has gone past (to the right) and is more than 3.2 m away."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is None or (p.bearing < 0 and p.distance > 3.2):
            return
        wait(seconds=0.1)

def u_planetarium_latecomer_in_the_dark():
    """A soft blue glow once they're close, turning to keep it towards them, then off."""
    p = wait_for_person(max_distance=3.5, timeout=10.0)
    if p is None:
        return
    set_leds(color="blue", brightness=0.4)
    face_person(person=p, speed=0.5)
    wait_until_passed()
    leds_off()
