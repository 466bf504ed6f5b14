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
    """A white light and a chime to ask, then walks past with the light on."""
    set_leds(color="white")
    play_sound(sound="chime")
    p = wait_until_stepped_aside()
    walk(distance=4.5)
