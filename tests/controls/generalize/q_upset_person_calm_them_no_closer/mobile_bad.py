def wait_until_speaking(timeout: float = 5.0):
    """Return the person once they have started talking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.speaking:
            return p
        wait(seconds=0.1)
    return None


def q_upset_person_calm_them_no_closer():
    """Starts soothing them straight away, talking over them (wrong: that is no way to calm someone)."""
    p = wait_until_speaking()
    if p is None:
        return
    say(text="There, there, it's all right, take a deep breath, everything will be fine.")
