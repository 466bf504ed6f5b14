def t_shake_no_then_nod_yes_twice():
    """Nods first, then shakes (wrong order)."""
    for i in range(2):
        tilt_head(angle=0.3)
        tilt_head(angle=0.0)
    pan_head(angle=0.5)
    pan_head(angle=-0.5)
    pan_head(angle=0.0)
