def b_white_half_brightness(seconds: float = 4.0):
    """White for four seconds (wrong: at full brightness)."""
    set_light(color="white", pattern="solid", brightness=1.0, duration=seconds)
