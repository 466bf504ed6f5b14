def wait_until_leaving(timeout: float = 5.0):
    """Return the person once they start to walk off, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None


def i_end_of_day_goodnight_settle():
    """A chime and a white glow as a goodbye, then LEDs off and the body lowered, nose down."""
    p = wait_until_leaving()
    if p is None:
        return
    play_sound(sound="chime")
    set_leds(color="white", duration=1.5)
    wait(seconds=2.0)
    leds_off()
    set_body_pose(height=-0.15, pitch=0.25, speed_scale=0.3)
