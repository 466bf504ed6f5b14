def m_blink_red_scratch_that_blue():
    """The blue blink pattern for two seconds, at 80 % brightness."""
    set_leds(color="blue", pattern="blink", brightness=0.8, duration=2.0)
    wait(seconds=2.4)
