def wait_until_round_the_corner(timeout: float = 25.0):
    """Wait until the person has turned the corner at the end of the lane (moved off sideways)."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is None or abs(p.y) > 0.5:
            return
        wait(seconds=0.1)

def u_poolside_boy_sets_off():
    """Waits until he has turned the corner before calling out (wrong: he's too far away by then)."""
    wait_until_round_the_corner()
    say(text="Walk, don't run!")
