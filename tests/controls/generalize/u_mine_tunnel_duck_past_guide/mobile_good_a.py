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

def u_mine_tunnel_duck_past_guide():
    """Asks the guide to let it by, then ducks its head and drives past, looking up again after."""
    say(text="Excuse me, could you let me by, please?")
    p = wait_until_stepped_aside()
    tilt_head(angle=0.5)
    move_forward(distance=4.5, speed=0.4)
    look_forward()
