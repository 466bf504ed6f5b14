def m_quick_double_blink_green():
    """Two green flashes a second long each (wrong: each under half a second)."""
    for i in range(2):
        set_light(color="green")
        wait(seconds=1.0)
        lights_off()
        wait(seconds=0.5)
