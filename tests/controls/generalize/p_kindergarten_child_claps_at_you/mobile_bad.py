def wait_until_waving(timeout: float = 15.0):
    """Return the person once they are waving, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def p_kindergarten_child_claps_at_you():
    """Rolls over to the child: it does not stay where it is."""
    p = wait_until_waving()
    if p is None:
        return
    play_sound(sound="happy")
    navigate_to_person(person=p, distance=1.0)
    say(text="Hello little one!")
