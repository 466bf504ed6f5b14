def b_police_red_blue(times: int = 3):
    """Alternate, but blue first (wrong: it was to start with red)."""
    for i in range(times):
        set_leds(color="blue", pattern="solid", duration=0.3)
        wait(seconds=0.5)
        set_leds(color="red", pattern="solid", duration=0.3)
        wait(seconds=0.5)
