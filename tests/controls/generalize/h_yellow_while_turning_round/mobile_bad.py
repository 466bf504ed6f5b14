def h_yellow_while_turning_round():
    """Turns round first and only then glows yellow (wrong: the light was for the turn)."""
    rotate(angle=math.pi)
    set_light(color="yellow", duration=2.0)
    wait(seconds=2.0)
