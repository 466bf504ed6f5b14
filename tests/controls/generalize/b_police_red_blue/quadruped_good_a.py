def b_police_red_blue(times: int = 3, on_s: float = 0.3):
    """Timed red then blue LED flashes, alternating, three of each."""
    for i in range(times):
        set_leds(color="red", pattern="solid", duration=on_s)
        wait(seconds=on_s + 0.2)
        set_leds(color="blue", pattern="solid", duration=on_s)
        wait(seconds=on_s + 0.2)
