def g_all_clear_right_then_left():
    """Pan right, speak, pan left, speak, back to the front."""
    pan_head(angle=-1.0)
    say(text="All clear on this side.")
    pan_head(angle=1.0)
    say(text="All clear over here too.")
    look_forward()
