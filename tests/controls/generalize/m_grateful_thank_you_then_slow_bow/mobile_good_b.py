def m_grateful_thank_you_then_slow_bow():
    """The words, a pause, then a bow of a second down, a second held and a second up."""
    say(text="Thank you. That means a lot to me!")
    wait(seconds=0.3)
    tilt_head(angle=0.5, speed=0.5)
    wait(seconds=1.0)
    look_forward(speed=0.5)
