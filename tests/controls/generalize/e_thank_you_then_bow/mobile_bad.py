def e_thank_you_then_bow():
    """Bow while saying it (wrong: the bow must come after the words)."""
    say(text="Thank you all for coming.", wait=False)
    tilt_head(angle=0.6, speed=1.5)
    wait(seconds=2.0)
    look_forward(speed=1.5)
