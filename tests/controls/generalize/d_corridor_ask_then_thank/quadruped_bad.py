def wait_for_aside(timeout: float = 35.0):
    """Wait until the person has stepped to the side and stopped; True if they did."""
    for i in range(int(timeout / 0.2)):
        p = nearest_person()
        if p is None or (abs(p.y) > 0.6 and not p.walking):
            return True
        wait(seconds=0.2)
    return False


def d_corridor_ask_then_thank():
    """Ask with a beep and walk past (wrong: no thanks)."""
    walk(distance=1.0, speed=0.3)
    play_sound(sound="beep")
    if wait_for_aside(timeout=35.0):
        navigate_to(x=5.0, y=-0.35, speed=0.4)
