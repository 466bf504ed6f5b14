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
    """When they have finished, a slow head shake with a purple light."""
    wait_until_done(lines=3)
    set_light(color="purple", duration=2.0)
    pan_head(angle=0.5, speed=1.0)
    pan_head(angle=-0.3, speed=1.0)
    look_forward(speed=1.0)
