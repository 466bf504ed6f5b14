def b_white_half_brightness(brightness: float = 0.5):
    """White at half brightness (wrong: two seconds, not four)."""
    set_leds(color="white", pattern="solid", brightness=brightness, duration=2.0)
