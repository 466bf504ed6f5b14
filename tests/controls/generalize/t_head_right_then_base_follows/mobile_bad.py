def t_head_right_then_base_follows():
    """Turns the base first and only then glances right and back (wrong order)."""
    rotate(angle=-math.pi / 2)
    pan_head(angle=-math.pi / 2)
    look_forward()
