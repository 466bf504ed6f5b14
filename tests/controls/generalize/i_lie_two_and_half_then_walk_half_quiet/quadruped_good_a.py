def i_lie_two_and_half_then_walk_half_quiet():
    """Lie down, stay down two and a half seconds, stand, walk half a metre."""
    lie_down()
    wait(seconds=2.5)
    stand()
    walk(distance=0.5)
