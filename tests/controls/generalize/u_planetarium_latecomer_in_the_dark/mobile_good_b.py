def wait_until_passed(timeout: float = 12.0):
    """Wait until the person has gone past (to the right) and is more than 3.2 m away."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is None or (p.bearing < 0 and p.distance > 3.2):
            return
        wait(seconds=0.1)

def u_planetarium_latecomer_in_the_dark():
    """Once the latecomer is close, a faint orange glow while its head follows them; off once they've passed."""
    p = wait_for_person(max_distance=3.5, timeout=10.0)
    if p is None:
        return
    set_light(color="orange", brightness=0.2)
    for i in range(30):
        q = nearest_person()
        if q is None or q.distance > 3.3:
            break
        look_at_person(person=q, speed=1.0)
        wait(seconds=0.1)
    wait_until_passed()
    lights_off()
    look_forward(speed=0.5)
