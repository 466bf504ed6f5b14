def wait_until_waving(timeout: float = 10.0):
    """Return the person once they are waving, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None

def u_concert_glow_stick_wave():
    """A cyan glow while its base rocks left and right on the spot."""
    p = wait_until_waving()
    if p is None:
        return
    set_light(color="cyan", brightness=0.8)
    rotate(angle=0.3, speed=0.8)
    rotate(angle=-0.6, speed=0.8)
    rotate(angle=0.6, speed=0.8)
    rotate(angle=-0.3, speed=0.8)
    wait(seconds=0.5)
    lights_off()
