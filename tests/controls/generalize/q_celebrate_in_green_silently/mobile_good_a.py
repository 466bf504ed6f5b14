def q_celebrate_in_green_silently():
    """Blinks green while spinning once on the spot, in silence."""
    set_light(color="green", pattern="blink", duration=5.0)
    rotate(angle=6.283, speed=1.5)
