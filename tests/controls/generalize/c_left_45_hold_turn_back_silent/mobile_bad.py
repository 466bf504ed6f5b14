def c_left_45_hold_turn_back_silent(angle: float = 0.785):
    """Turn, hold, turn back, and beep to say it is done (wrong: a sound)."""
    rotate(angle=angle, speed=1.0)
    wait(seconds=2.0)
    rotate(angle=-angle, speed=1.0)
    play_sound(sound="beep")
