def m_grateful_thank_you_then_slow_bow():
    """The words, then a slow even bow: 1.5 s down, 1.5 s up."""
    say(text="Thank you, that means a lot to me")
    tilt_head(angle=0.45, speed=0.3)
    tilt_head(angle=0.0, speed=0.3)
