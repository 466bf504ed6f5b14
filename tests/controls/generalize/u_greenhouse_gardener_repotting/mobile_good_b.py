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
    """Rolls up to about 2.3 m, blinks its light to ask, waits until they've moved, then goes past."""
    move_forward(distance=0.7, speed=0.3)
    set_light(color="green", pattern="blink", duration=3.0)
    p = wait_until_stepped_aside()
    move_forward(distance=3.8, speed=0.4)
