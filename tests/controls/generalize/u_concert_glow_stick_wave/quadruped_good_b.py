def wait_until_waving(timeout: float = 10.0):
    """Return the person once they are waving, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None

def u_concert_glow_stick_wave():
    """A pink glow while it twists its body left and right, feet planted."""
    p = wait_until_waving()
    if p is None:
        return
    set_leds(color="pink", brightness=0.7)
    set_body_pose(yaw=0.3, speed_scale=0.8)
    set_body_pose(yaw=-0.3, speed_scale=0.8)
    set_body_pose(yaw=0.3, speed_scale=0.8)
    set_body_pose(yaw=0.0, speed_scale=0.8)
    wait(seconds=0.5)
    leds_off()
