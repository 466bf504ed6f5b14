def p_several_white_flashes_during_full_circle_right():
    """Blinks white for 2.5 s (five flashes) as it starts a full circle right."""
    set_light(color="white", pattern="blink", duration=2.5)
    rotate(angle=-2 * math.pi)
