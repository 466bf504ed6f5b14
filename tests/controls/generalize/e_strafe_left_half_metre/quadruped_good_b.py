def e_strafe_left_half_metre():
    """Two sideways steps of 25 cm."""
    translate(left=0.25, speed=0.2)
    wait(seconds=0.3)
    translate(left=0.25, speed=0.2)
