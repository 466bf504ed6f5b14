def wait_until_waving(timeout: float = 10.0):
    """Return the person once they are waving, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None

def u_concert_glow_stick_wave():
    """Spins once round on the spot with its light on (wrong: a spin is not a sway)."""
    p = wait_until_waving()
    if p is None:
        return
    set_light(color="purple")
    rotate(angle=6.28, speed=1.5)
    lights_off()
