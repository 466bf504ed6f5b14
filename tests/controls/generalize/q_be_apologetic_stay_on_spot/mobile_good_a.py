def q_be_apologetic_stay_on_spot():
    """Says sorry and bows its head, holding it down a second, then looks up again."""
    say(text="I'm so sorry.")
    tilt_head(angle=0.4, speed=1.0)
    wait(seconds=1.0)
    look_forward(speed=1.0)
