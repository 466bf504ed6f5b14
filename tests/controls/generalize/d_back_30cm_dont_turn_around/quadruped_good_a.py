def d_back_30cm_dont_turn_around(distance: float = 0.3):
    """Walk backwards 30 cm, still facing the shelf."""
    walk(distance=-distance, speed=0.2)
