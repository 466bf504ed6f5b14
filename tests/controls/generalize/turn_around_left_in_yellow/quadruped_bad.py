def turn_around_left_in_yellow(speed: float = 1.0):
    """Turn around to the left, then light up yellow (the light comes too late)."""
    rotate(angle=math.pi, speed=speed)
    set_leds(color="yellow", pattern="solid", brightness=1.0, duration=2.0)
