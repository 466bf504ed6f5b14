def m_blink_red_scratch_that_blue():
    """Four blue blinks by hand."""
    for i in range(4):
        set_light(color="blue")
        wait(seconds=0.3)
        lights_off()
        wait(seconds=0.3)
