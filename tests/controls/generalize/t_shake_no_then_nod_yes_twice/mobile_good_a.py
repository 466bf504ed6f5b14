def t_shake_no_then_nod_yes_twice():
    """Left-right-centre shake, then two nods."""
    pan_head(angle=0.5)
    pan_head(angle=-0.5)
    pan_head(angle=0.0)
    for i in range(2):
        tilt_head(angle=0.3)
        tilt_head(angle=0.0)
