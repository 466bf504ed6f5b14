def j_steady_cyan_then_pulse_before_dark():
    """Steady cyan 2 s, cyan pulse 3 s, off."""
    set_light(color="cyan")
    wait(seconds=2.0)
    set_light(color="cyan", pattern="pulse")
    wait(seconds=3.0)
    lights_off()
