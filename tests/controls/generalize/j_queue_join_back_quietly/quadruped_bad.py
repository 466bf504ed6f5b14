def j_queue_join_back_quietly():
    """Walks up behind them but blinks its LEDs at them (wrong: no lights; it asks them to move)."""
    walk(distance=1.9, speed=0.3)
    set_leds(color="yellow", pattern="blink", duration=1.0)
    wait(seconds=3.0)
