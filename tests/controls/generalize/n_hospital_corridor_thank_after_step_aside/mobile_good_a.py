def wait_until_aside(timeout: float = 15.0):
    """Return the person once they are stepping aside or have stepped out of the middle, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and (p.walking or abs(p.y) > 0.5):
            return p
        wait(seconds=0.1)
    return None


def n_hospital_corridor_thank_after_step_aside():
    """Comes within 3 m, asks, waits for them to step aside, thanks them, drives past."""
    move_forward(distance=0.6)
    say(text="Excuse me, could I get through, please?")
    p = wait_until_aside()
    if p is not None:
        say(text="Thank you!")
    navigate_to(x=4.5, y=-0.4)
