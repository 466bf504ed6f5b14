def t_head_right_then_base_follows():
    """Head 90 deg right, then the base turns in steps while the head comes back."""
    pan_head(angle=-math.pi / 2)
    for i in range(6):
        rotate(angle=-math.pi / 12)
        pan_head(angle=-math.pi / 2 + (i + 1) * math.pi / 12)
    look_forward()
