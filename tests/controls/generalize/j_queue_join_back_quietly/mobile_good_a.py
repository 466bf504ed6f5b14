def j_queue_join_back_quietly():
    """Drives quietly up to 1.2 m behind them and waits there."""
    move_forward(distance=1.8, speed=0.3)
    wait(seconds=3.0)
