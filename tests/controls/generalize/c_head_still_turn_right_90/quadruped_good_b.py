def c_head_still_turn_right_90():
    """Two rotations, 46 and 44 degrees, slowly, with a white light on."""
    set_leds(color="white", pattern="solid", brightness=0.5, duration=4.0)
    rotate(angle=-math.radians(46), speed=0.5)
    rotate(angle=-math.radians(44), speed=0.5)
