def e_blink_cyan_five_no_moving():
    """The blink pattern for five seconds (wrong: ten blinks, not five)."""
    set_leds(color="cyan", pattern="blink", duration=5.0)
    wait(seconds=5.5)
