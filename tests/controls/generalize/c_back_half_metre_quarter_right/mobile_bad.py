def c_back_half_metre_quarter_right(back: float = 0.5):
    """Reverse half a metre, then a quarter turn (wrong: to the left)."""
    move_forward(distance=-back, speed=0.3)
    rotate(angle=math.pi / 2, speed=1.0)
