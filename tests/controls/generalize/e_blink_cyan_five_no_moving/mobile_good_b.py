def e_blink_cyan_five_no_moving():
    """The blink pattern (2 Hz) for two and a half seconds: five blinks."""
    set_light(color="cyan", pattern="blink", duration=2.5)
    wait(seconds=3.0)
