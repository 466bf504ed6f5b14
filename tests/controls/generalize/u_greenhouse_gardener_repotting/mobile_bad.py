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
    """Drives right up to the gardener before asking (wrong: closer than two metres)."""
    move_forward(distance=1.8, speed=0.4)
    say(text="Excuse me, could I get by?")
    p = wait_until_stepped_aside()
    move_forward(distance=2.7, speed=0.4)
