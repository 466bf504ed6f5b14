def p_several_white_flashes_during_full_circle_right():
    """Five fifths of a circle right, a white flash at the start of each."""
    for i in range(5):
        set_light(color="white", duration=0.4)
        rotate(angle=-2 * math.pi / 5)
