def wait_until_passed(timeout: float = 12.0):
    """Wait until the person has gone past (to the right) and is more than 3.2 m away."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is None or (p.bearing < 0 and p.distance > 3.2):
            return
        wait(seconds=0.1)

def u_planetarium_latecomer_in_the_dark():
    """A soft white glow from the start until the latecomer has gone past, then dark again."""
    set_light(color="white", brightness=0.3)
    wait_until_passed()
    lights_off()
    wait(seconds=0.5)
