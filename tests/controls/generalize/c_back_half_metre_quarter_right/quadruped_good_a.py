def c_back_half_metre_quarter_right(back: float = 0.5):
    """Walk backwards half a metre, then rotate a quarter turn to the right."""
    walk(distance=-back, speed=0.3)
    rotate(angle=-math.pi / 2, speed=0.8)
