def l_canteen_queue_wait_your_turn():
    """Walks up closer to the person ahead (wrong: stay right where you are)."""
    walk(distance=1.2)
    wait(seconds=3.0)
