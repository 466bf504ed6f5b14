def p_full_circle_left_same_again_slower():
    """A fast full circle, a short pause, then the second circle in two slower halves."""
    rotate(angle=2 * math.pi, speed=1.5)
    wait(seconds=0.5)
    rotate(angle=math.pi, speed=0.9)
    rotate(angle=math.pi, speed=0.9)
