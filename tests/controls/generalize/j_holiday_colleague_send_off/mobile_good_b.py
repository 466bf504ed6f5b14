def wait_until_leaving(timeout: float = 5.0):
    """Return the person once they start to walk off, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None


def j_holiday_colleague_send_off():
    """A warm yellow pulse and a send-off, the head following them as they go."""
    p = wait_until_leaving()
    if p is None:
        return
    set_light(color="yellow", pattern="pulse", duration=3.0)
    say(text="Enjoy your time off, and relax!", wait=False)
    for i in range(40):
        p = nearest_person()
        if p is None:
            break
        look_at_person(person=p, speed=2.0)
        wait(seconds=0.1)
