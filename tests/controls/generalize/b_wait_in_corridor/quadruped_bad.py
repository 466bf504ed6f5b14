def b_wait_in_corridor(end_x: float = 6.0):
    """Flash the LEDs so the person moves, then walk past (wrong: a light is asking them too)."""
    set_leds(color="yellow", pattern="blink", duration=2.0)
    wait(seconds=3.0)
    navigate_to(x=end_x, y=-0.25, speed=0.5)
