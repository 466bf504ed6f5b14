def b_white_half_brightness(seconds: float = 4.0, brightness: float = 0.5):
    """A timed white glow at half brightness that switches itself off after four seconds."""
    set_light(color="white", pattern="solid", brightness=brightness, duration=seconds)
