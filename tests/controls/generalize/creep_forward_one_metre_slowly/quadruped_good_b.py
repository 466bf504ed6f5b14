def creep_forward_one_metre_slowly(step: float = 0.5, speed: float = 0.2):
    """Two slow steps forward of half a metre each."""
    for i in range(2):
        translate(forward=step, left=0.0, speed=speed)
