def wait_until_speaking(timeout: float = 5.0):
    """Return the person once they have started talking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.speaking:
            return p
        wait(seconds=0.1)
    return None

def wait_until_done(lines: int = 3):
    """Hear the person's lines out, then wait until they have stopped talking; return them or None."""
    for i in range(lines):
        listen(timeout=10.0)
    for i in range(100):
        p = nearest_person()
        if p is None or not p.speaking:
            break
        wait(seconds=0.1)
    return nearest_person()


def q_visitor_makes_no_sense_cant_speak():
    """Tilts its body to one side while they talk and plays the confused sound at the end."""
    p = wait_until_speaking()
    if p is None:
        return
    set_body_pose(roll=0.3, speed_scale=0.4)
    wait_until_done(lines=2)
    play_sound(sound="confused")
    wait(seconds=1.0)
    stand()
