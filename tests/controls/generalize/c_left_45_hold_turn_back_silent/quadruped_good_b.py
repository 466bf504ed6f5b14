def c_left_45_hold_turn_back_silent():
    """Turn slowly, glow white while holding, turn back slowly."""
    rotate(angle=math.radians(45), speed=0.6)
    set_leds(color="white", pattern="solid", brightness=0.5, duration=1.9)
    wait(seconds=1.9)
    rotate(angle=-math.radians(45), speed=0.6)
