def c_cyan_while_going_two_metres():
    """Cyan while walking two metres (wrong: the light is left on at the end)."""
    set_leds(color="cyan", pattern="solid")
    walk(distance=2.0, speed=0.5)
    wait(seconds=1.0)
