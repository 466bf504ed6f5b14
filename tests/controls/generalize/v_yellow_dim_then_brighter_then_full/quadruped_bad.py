def v_yellow_dim_then_brighter_then_full():
    """One steady full yellow glow for three seconds (no steps)."""
    set_leds(color="yellow", duration=3.0)
    wait(seconds=3.2)
