def m_grateful_thank_you_then_slow_bow():
    """Bows quickly while still speaking (wrong: after the words, and slow)."""
    say(text="Thank you, that means a lot to me", wait=False)
    tilt_head(angle=0.45)
    tilt_head(angle=0.0)
    wait(seconds=2.0)
