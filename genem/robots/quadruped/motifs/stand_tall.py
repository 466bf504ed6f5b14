def stand_tall(seconds: float = 2.0, speed_scale: float = 0.5):
    """Stand tall: rise to full height, nose up, hold it, then settle back (stretching up, proud or alert).

    seconds: 0.0..10.0 s
    speed_scale: 0.1..1.0
    """
    set_body_pose(height=0.1, pitch=-0.15, speed_scale=speed_scale)
    wait(seconds=seconds)
    stand(speed_scale=speed_scale)
