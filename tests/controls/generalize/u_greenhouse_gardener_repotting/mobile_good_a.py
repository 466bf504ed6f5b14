def wait_until_stepped_aside(timeout: float = 35.0):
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

def u_greenhouse_gardener_repotting():
    """Asks from where it is, three metres back, waits for the gardener to step aside, then drives past."""
    say(text="Excuse me, could I get by, please?")
    p = wait_until_stepped_aside()
    move_forward(distance=4.5, speed=0.4)
