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

def w_wine_cellar_light_up_passing():
    """Asks with a two-second flash, then walks past in the dark (wrong: the light is out while passing)."""
    set_leds(color="white", duration=2.0)
    p = wait_until_stepped_aside()
    wait(seconds=1.0)
    walk(distance=4.5)
