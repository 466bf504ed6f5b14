def o_alternate_glances_l_r_l_r(angle: float = 0.5):
    """Four quick glances, alternating, back to the centre after each."""
    for side in [1, -1, 1, -1]:
        pan_head(angle=side * angle, speed=2.5)
        wait(seconds=0.3)
        pan_head(angle=0.0, speed=2.5)
