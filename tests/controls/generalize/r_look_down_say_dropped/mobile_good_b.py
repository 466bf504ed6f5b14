def r_look_down_say_dropped():
    """Looks down and a little to the left at the floor, says it, and stays looking down."""
    tilt_head(angle=0.7, speed=0.8)
    pan_head(angle=0.3, speed=0.8)
    say(text="Hmm... I seem to have dropped something.")
