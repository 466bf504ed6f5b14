def f_glance_right_half_second():
    """Turn on the spot 30 degrees right and straight back."""
    rotate(angle=-math.radians(30), speed=1.2)
    wait(seconds=0.3)
    rotate(angle=math.radians(30), speed=1.2)
