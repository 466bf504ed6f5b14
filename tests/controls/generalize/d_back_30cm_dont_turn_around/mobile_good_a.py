def d_back_30cm_dont_turn_around(distance: float = 0.3):
    """Reverse 30 cm, still facing the shelf."""
    move_forward(distance=-distance, speed=0.2)
