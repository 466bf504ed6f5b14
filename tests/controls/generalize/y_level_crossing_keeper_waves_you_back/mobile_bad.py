def y_level_crossing_keeper_waves_you_back():
    """Reverses a metre straight away (wrong: before she waves)."""
    move_forward(distance=-1.0, speed=0.4)
    wait(seconds=3.0)
