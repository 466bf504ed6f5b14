def wait_until_waving(timeout: float = 10.0):
    """Return the person once they wave, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def q_snagged_on_cable_ask_for_help():
    """When they wave, looks at them and asks them to help free it from the cable."""
    p = wait_until_waving()
    if p is None:
        return
    look_at_person(person=p)
    say(text="Could you help me, please? I'm caught on a cable.")
