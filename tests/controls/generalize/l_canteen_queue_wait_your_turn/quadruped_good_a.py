def l_canteen_queue_wait_your_turn():
    """Stands and waits, quiet and dark."""
    wait(seconds=8.0)
