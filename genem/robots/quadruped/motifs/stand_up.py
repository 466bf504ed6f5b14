def stand_up(speed: float = 0.5):
    """Stand up: rise to the normal standing pose, level and ready (after sitting, lying or any pose).

    speed: 0.1..1.0
    """
    stand(speed_scale=speed)
