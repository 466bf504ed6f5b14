def e_thank_you_then_bow():
    """Look at the audience, thank them, bow slowly and come back up."""
    say(text="Thank you all for coming! It was a pleasure.")
    tilt_head(angle=0.45, speed=0.8)
    wait(seconds=1.7)
    tilt_head(angle=0.0, speed=0.8)
