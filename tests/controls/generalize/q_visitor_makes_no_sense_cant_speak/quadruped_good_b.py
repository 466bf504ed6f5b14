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
    """At the end, glances its body left and right with a yellow blink."""
    wait_until_done(lines=3)
    set_leds(color="yellow", pattern="blink", duration=2.0)
    set_body_pose(yaw=0.35)
    set_body_pose(yaw=-0.35)
    stand()
