def j_steady_cyan_then_pulse_before_dark():
    """Steady cyan for the whole five seconds (wrong: it was to pulse after two)."""
    set_light(color="cyan")
    wait(seconds=5.0)
    lights_off()
