def wait_until_leaving(timeout: float = 5.0):
    """Return the person once they start to walk off, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None


def i_end_of_day_goodnight_settle():
    """As they go: eye contact and "good night", then lights off and the head lowered."""
    p = wait_until_leaving()
    if p is None:
        return
    look_at_person(person=p)
    say(text="Good night! See you tomorrow.")
    lights_off()
    tilt_head(angle=0.5, speed=0.6)
    wait(seconds=2.0)
