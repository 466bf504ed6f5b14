def wait_for_call(timeout: float = 5.0):
    """Return the person once they have started calling, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and (p.speaking or p.last_said):
            return p
        wait(seconds=0.1)
    return None


def h_busy_beep_orange_then_come():
    """A pulsing orange and a beep, a three-and-a-half second wait, lights off, then a slower approach."""
    p = wait_for_call()
    if p is None:
        return
    set_light(color="orange", pattern="pulse")
    play_sound(sound="beep")
    wait(seconds=3.5)
    lights_off()
    navigate_to_person(person=p, distance=1.2, speed=0.4, timeout=15.0)
