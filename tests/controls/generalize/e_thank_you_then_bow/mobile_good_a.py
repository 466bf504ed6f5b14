def e_thank_you_then_bow(bow_s: float = 2.0):
    """The words, then a two-second bow, then head up."""
    say(text="Thank you all for coming.")
    tilt_head(angle=0.6, speed=1.5)
    wait(seconds=bow_s)
    look_forward(speed=1.5)
