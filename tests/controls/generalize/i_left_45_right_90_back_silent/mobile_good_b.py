def i_left_45_right_90_back_silent():
    """The same three turns done slowly, with a short pause after each."""
    for angle in [45, -90, 45]:
        rotate(angle=math.radians(angle), speed=0.5)
        wait(seconds=0.5)
