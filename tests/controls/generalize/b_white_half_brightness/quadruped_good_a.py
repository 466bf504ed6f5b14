def b_white_half_brightness(seconds: float = 4.0, brightness: float = 0.5):
    """LEDs white at half brightness for four seconds."""
    set_leds(color="white", pattern="solid", brightness=brightness, duration=seconds)
