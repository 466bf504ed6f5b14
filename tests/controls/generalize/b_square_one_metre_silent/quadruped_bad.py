def b_square_one_metre_silent(side: float = 1.0):
    """Walk the square with a beep at each corner (wrong: it was told no sounds)."""
    for i in range(4):
        walk(distance=side, speed=0.5)
        play_sound(sound="beep")
        rotate(angle=math.pi / 2, speed=1.0)
