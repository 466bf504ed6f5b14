def d_back_30cm_dont_turn_around():
    """Turn round, drive 30 cm, turn back (wrong: it turned around)."""
    rotate(angle=math.pi, speed=1.0)
    move_forward(distance=0.3, speed=0.3)
    rotate(angle=-math.pi, speed=1.0)
