def turn_around_left_in_yellow(speed: float = 1.0):
    """Light up yellow, turn half a turn to the left, then turn the light off."""
    set_leds(color="yellow", pattern="solid", brightness=1.0)
    rotate(angle=math.pi, speed=speed)
    leds_off()
