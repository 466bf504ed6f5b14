def i_lie_two_and_half_then_walk_half_quiet():
    """A quick lie-down and get-up, then a slow half-metre walk."""
    lie_down(speed_scale=1.0)
    wait(seconds=2.5)
    stand(speed_scale=1.0)
    walk(distance=0.5, speed=0.25)
