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
    """Blinks orange to ask, then walks past with its nose tipped down."""
    set_leds(color="orange", pattern="blink", duration=3.0)
    p = wait_until_stepped_aside()
    set_body_pose(pitch=0.25)
    walk(distance=4.5, speed=0.3)
    set_body_pose(pitch=0.0)
