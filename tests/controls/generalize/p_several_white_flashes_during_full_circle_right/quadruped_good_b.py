def p_several_white_flashes_during_full_circle_right():
    """Blinks white for 3 s while spinning right at 1.2 rad/s."""
    set_leds(color="white", pattern="blink", duration=3.0)
    rotate(angle=-2 * math.pi, speed=1.2)
