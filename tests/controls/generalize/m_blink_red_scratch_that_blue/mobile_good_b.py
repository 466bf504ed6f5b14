def m_blink_red_scratch_that_blue():
    """Two seconds of the 2 Hz blue blink pattern: four blinks."""
    set_light(color="blue", pattern="blink", duration=2.0)
    wait(seconds=2.3)
