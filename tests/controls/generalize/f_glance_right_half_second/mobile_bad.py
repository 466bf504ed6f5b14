def f_glance_right_half_second():
    """Looks right and stays there (wrong: it never looks back, and not just half a second)."""
    pan_head(angle=-0.6, speed=2.0)
    wait(seconds=0.5)
