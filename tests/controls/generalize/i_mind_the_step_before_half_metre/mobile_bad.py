def i_mind_the_step_before_half_metre():
    """Drives first and speaks after (wrong order)."""
    move_forward(distance=0.5)
    say(text="Please mind the step")
