def c_back_half_metre_quarter_right(distance: float = 0.5):
    """Walk half a metre and turn right (wrong: it walks forwards, not back)."""
    walk(distance=distance, speed=0.3)
    rotate(angle=-math.pi / 2, speed=0.8)
