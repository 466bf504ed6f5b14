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
    """A chime to ask, walks past, turns round and plays the happy sound."""
    play_sound(sound="chime")
    p = wait_until_stepped_aside()
    walk(distance=4.2)
    rotate(angle=3.1416)
    play_sound(sound="happy")
    wait(seconds=1.0)
