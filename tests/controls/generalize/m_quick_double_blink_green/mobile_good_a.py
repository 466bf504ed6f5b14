def m_quick_double_blink_green():
    """Two quarter-second green flashes, then dark."""
    for i in range(2):
        set_light(color="green")
        wait(seconds=0.25)
        lights_off()
        wait(seconds=0.25)
