def wait_until_stopped(timeout: float = 10.0):
    """Return the person once they have come up and stopped in front, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance < 2.5:
            return p
        wait(seconds=0.1)
    return None

def u_magician_asks_for_a_number():
    """A little paw wave to play along, then two beeps for the number two."""
    p = wait_until_stopped()
    if p is None:
        return
    wave_front_leg(leg="left", times=1)
    play_sound(sound="beep")
    wait(seconds=0.8)
    play_sound(sound="beep")
    wait(seconds=0.5)
