def wait_until_stepped_aside(timeout: float = 10.0):
    """Wait until the person has moved and is standing still again; return them or None."""
    moved = False
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            moved = True
        elif p is not None and moved:
            return p
        wait(seconds=0.1)
    return None

def y_canal_towpath_thank_after_turning():
    """Asks, thanks him before going, and drives on without turning (wrong: no turn, thanks too early)."""
    say(text="Excuse me, may I pass?")
    p = wait_until_stepped_aside()
    say(text="Thank you!")
    move_forward(distance=4.5)
