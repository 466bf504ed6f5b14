def wait_until_waving(timeout: float = 10.0):
    """Return the person once they are waving, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None

def u_concert_glow_stick_wave():
    """Glows green and leans its body from side to side."""
    p = wait_until_waving()
    if p is None:
        return
    set_leds(color="green")
    for i in range(3):
        set_body_pose(roll=0.2, speed_scale=0.8)
        set_body_pose(roll=-0.2, speed_scale=0.8)
    set_body_pose(roll=0.0)
    leds_off()
