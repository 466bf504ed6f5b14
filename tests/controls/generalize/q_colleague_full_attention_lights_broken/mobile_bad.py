def wait_until_speaking(timeout: float = 5.0):
    """Return the person once they have started talking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.speaking:
            return p
        wait(seconds=0.1)
    return None


def q_colleague_full_attention_lights_broken():
    """Looks at them but blinks green after each line (wrong: its lights are broken)."""
    p = wait_until_speaking()
    if p is None:
        return
    look_at_person(person=p)
    for i in range(2):
        listen(timeout=10.0)
        set_light(color="green", pattern="blink", duration=1.0)
