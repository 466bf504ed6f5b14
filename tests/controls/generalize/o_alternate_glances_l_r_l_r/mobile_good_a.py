def o_alternate_glances_l_r_l_r():
    """Head left, right, left, right, swinging straight across, then front."""
    for i in range(2):
        pan_head(angle=0.6)
        pan_head(angle=-0.6)
    look_forward()
