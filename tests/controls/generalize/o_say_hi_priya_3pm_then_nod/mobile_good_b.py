def o_say_hi_priya_3pm_then_nod():
    """Says it with different punctuation, a short beat, then a slower, deeper nod."""
    say(text="Hi Priya — your 3 pm is here!")
    wait(seconds=0.3)
    tilt_head(angle=0.4, speed=1.0)
    look_forward(speed=1.0)
