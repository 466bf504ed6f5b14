def wait_until_speaking(timeout: float = 5.0):
    """Return the person once they have started talking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.speaking:
            return p
        wait(seconds=0.1)
    return None



def o_gym_reception_listen_base_still():
    """Pulses its LEDs blue while they talk and gives a single nod near the end."""
    p = wait_until_speaking()
    if p is None:
        return
    set_leds(color="blue", pattern="pulse", brightness=0.6, duration=8.0)
    wait(seconds=7.0)
    set_body_pose(pitch=0.2, speed_scale=0.4)
    set_body_pose(pitch=0.0, speed_scale=0.4)
