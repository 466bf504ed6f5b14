def d_half_turn_anticlockwise_then_metre():
    """Turn left by half a circle slowly, then step one metre forward in two strides."""
    rotate(angle=math.pi, speed=0.6)
    translate(forward=0.5, left=0.0, speed=0.3)
    translate(forward=0.5, left=0.0, speed=0.3)
