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
    """Ducks its head first, beeps to ask, and keeps it down all the way past."""
    tilt_head(angle=0.4, speed=1.0)
    play_sound(sound="beep")
    p = wait_until_stepped_aside()
    move_forward(distance=4.5, speed=0.3)
    tilt_head(angle=0.0, speed=1.0)
