def e_two_metres_then_back_a_little():
    """Two metres, then back a whole metre (wrong: that is not a little)."""
    move_forward(distance=2.0, speed=0.5)
    move_forward(distance=-1.2, speed=0.5)
