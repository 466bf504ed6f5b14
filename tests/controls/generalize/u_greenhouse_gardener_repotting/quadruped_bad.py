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
    """Walks up to a metre from the gardener and then beeps (wrong: too close before they move)."""
    walk(distance=2.0, speed=0.4)
    play_sound(sound="beep")
    p = wait_until_stepped_aside()
    walk(distance=2.5, speed=0.4)
