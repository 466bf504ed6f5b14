def j_queue_join_back_quietly():
    """Walks quietly up behind them, stopping 1.1 m short."""
    walk(distance=1.9, speed=0.3)
    wait(seconds=3.0)
