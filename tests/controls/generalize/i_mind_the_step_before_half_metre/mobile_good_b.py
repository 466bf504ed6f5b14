def i_mind_the_step_before_half_metre():
    """Start saying it, and drive slowly half a metre while the words are still being spoken."""
    say(text="Please mind the step!", wait=False)
    move_forward(distance=0.5, speed=0.25)
    wait(seconds=0.5)
