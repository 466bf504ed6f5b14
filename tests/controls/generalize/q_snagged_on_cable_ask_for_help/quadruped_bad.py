def wait_until_waving(timeout: float = 10.0):
    """Return the person once they wave, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def q_snagged_on_cable_ask_for_help():
    """Tries to walk over to them to ask for help (wrong: its base is stuck)."""
    p = wait_until_waving()
    if p is None:
        return
    play_sound(sound="alert")
    face_person(person=p)
    walk(distance=0.5)
