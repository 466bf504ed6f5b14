def q_be_apologetic_stay_on_spot():
    """Says sorry while backing away (wrong: it must stay on the spot)."""
    say(text="Sorry, sorry!", wait=False)
    tilt_head(angle=0.4)
    move_forward(distance=-0.4, speed=0.3)
    look_forward()
