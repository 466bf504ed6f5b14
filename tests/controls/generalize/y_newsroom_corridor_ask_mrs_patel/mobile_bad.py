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

def y_newsroom_corridor_ask_mrs_patel():
    """Asks to be let through without her name (wrong: not by name)."""
    say(text="Excuse me, could you let me through?")
    p = wait_until_stepped_aside()
    move_forward(distance=4.5)
