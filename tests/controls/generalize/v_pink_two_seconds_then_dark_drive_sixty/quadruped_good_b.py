def v_pink_two_seconds_then_dark_drive_sixty():
    """A timed pink glow, then step 0.6 m forward."""
    set_leds(color="pink", duration=2.0)
    wait(seconds=2.2)
    translate(forward=0.6, speed=0.3)
