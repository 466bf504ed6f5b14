def i_lie_two_and_half_then_walk_half_quiet():
    """Walks first, then lies down and gets up (wrong order)."""
    walk(distance=0.5)
    lie_down()
    wait(seconds=2.5)
    stand()
