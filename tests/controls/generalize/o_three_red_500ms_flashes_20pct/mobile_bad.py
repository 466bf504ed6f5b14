def o_three_red_500ms_flashes_20pct():
    """Uses the blink pattern for 1.5 s (wrong: a 2 Hz blink is 250 ms on, 250 ms off, not 500/500)."""
    set_light(color="red", pattern="blink", brightness=0.2, duration=1.5)
    wait(seconds=2.0)
