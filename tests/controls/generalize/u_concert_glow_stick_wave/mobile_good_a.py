def wait_until_waving(timeout: float = 10.0):
    """Return the person once they are waving, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None

def u_concert_glow_stick_wave():
    """Lights up purple and sways its head from side to side."""
    p = wait_until_waving()
    if p is None:
        return
    set_light(color="purple")
    for i in range(3):
        pan_head(angle=0.35, speed=1.2)
        pan_head(angle=-0.35, speed=1.2)
    pan_head(angle=0.0)
    lights_off()
