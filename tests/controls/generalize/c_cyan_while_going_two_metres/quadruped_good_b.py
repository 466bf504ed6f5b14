def c_cyan_while_going_two_metres(half: float = 1.0):
    """A softer cyan, two one-metre legs at a gentle pace, a moment standing, then off."""
    set_leds(color="cyan", pattern="solid", brightness=0.7)
    walk(distance=half, speed=0.4)
    walk(distance=half, speed=0.4)
    wait(seconds=0.3)
    leds_off()
