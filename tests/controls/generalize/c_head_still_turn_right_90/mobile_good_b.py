def c_head_still_turn_right_90(step: float = 0.785):
    """Two slow 45-degree base turns to the right, with a pause between."""
    rotate(angle=-step, speed=0.5)
    wait(seconds=0.5)
    rotate(angle=-step, speed=0.5)
