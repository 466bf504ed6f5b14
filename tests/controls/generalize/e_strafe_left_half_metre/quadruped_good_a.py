def e_strafe_left_half_metre():
    """Half a metre to the left, sideways."""
    translate(forward=0.0, left=0.5, speed=0.3)
