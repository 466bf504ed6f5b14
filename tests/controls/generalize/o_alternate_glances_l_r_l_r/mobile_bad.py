def o_alternate_glances_l_r_l_r():
    """Starts on the wrong side: right, left, right, left."""
    for i in range(2):
        pan_head(angle=-0.6)
        pan_head(angle=0.6)
    look_forward()
