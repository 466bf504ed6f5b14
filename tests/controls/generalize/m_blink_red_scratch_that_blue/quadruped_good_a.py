def m_blink_red_scratch_that_blue():
    """Four timed blue flashes, slower."""
    for i in range(4):
        set_leds(color="blue", duration=0.4)
        wait(seconds=0.7)
