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
    """Switches on a white light, asks to get by, waits for them to step aside and drives past, light still on."""
    set_light(color="white")
    say(text="Excuse me, may I get by?")
    p = wait_until_stepped_aside()
    navigate_to(x=5.0, y=-0.2)
