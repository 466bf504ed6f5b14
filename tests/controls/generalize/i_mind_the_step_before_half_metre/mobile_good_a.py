def i_mind_the_step_before_half_metre():
    """Say the words, then drive half a metre with the head left as it is."""
    say(text="Please mind the step")
    move_forward(distance=0.5)
