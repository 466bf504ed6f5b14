def f_glance_right_half_second():
    """Turns right and stays turned (wrong: it never looks back in front)."""
    rotate(angle=-math.radians(30), speed=1.2)
    wait(seconds=0.5)
