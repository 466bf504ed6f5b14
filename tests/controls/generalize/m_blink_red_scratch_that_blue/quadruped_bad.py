def m_blink_red_scratch_that_blue():
    """Four red blinks (wrong: the correction asked for blue)."""
    for i in range(4):
        set_leds(color="red", duration=0.3)
        wait(seconds=0.6)
