def p_tenth_turn_right_then_full_circle_left():
    """A slow tenth right, a beat, then a fast circle left."""
    rotate(angle=-math.radians(36), speed=0.5)
    wait(seconds=0.3)
    rotate(angle=2 * math.pi, speed=1.2)
