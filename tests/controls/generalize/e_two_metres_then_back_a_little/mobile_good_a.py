def e_two_metres_then_back_a_little(back: float = 0.3):
    """Two metres ahead, then a little back."""
    move_forward(distance=2.0, speed=0.5)
    move_forward(distance=-back, speed=0.3)
