def wait_for_call(timeout: float = 5.0):
    """Return the person once they have started calling, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and (p.speaking or p.last_said):
            return p
        wait(seconds=0.1)
    return None


def h_busy_beep_orange_then_come():
    """When called: a beep and an orange glow, three seconds' wait, then over to a metre from them."""
    p = wait_for_call()
    if p is None:
        return
    play_sound(sound="beep")
    set_light(color="orange", duration=3.0)
    wait(seconds=3.0)
    navigate_to_person(person=p, distance=1.0, timeout=15.0)
