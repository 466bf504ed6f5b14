def e_two_metres_then_back_a_little():
    """Drive to two metres out, pause, then reverse 40 cm slowly."""
    navigate_to(x=2.0, y=0.0, speed=0.6)
    wait(seconds=0.5)
    walk(distance=-0.4, speed=0.2)
