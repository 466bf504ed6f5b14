def wait_until_stopped(timeout: float = 10.0):
    """Return the person once they have come up and stopped in front, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance < 2.5:
            return p
        wait(seconds=0.1)
    return None

def u_pool_lifeguard_warns_off_the_edge():
    """A happy sound and a green glow as thanks, then steps back 60 cm."""
    p = wait_until_stopped()
    if p is None:
        return
    play_sound(sound="happy")
    set_leds(color="green", duration=2.0)
    translate(forward=-0.6, speed=0.3)
