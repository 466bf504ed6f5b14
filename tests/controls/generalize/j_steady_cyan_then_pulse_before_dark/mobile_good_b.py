def j_steady_cyan_then_pulse_before_dark():
    """Steady cyan with its own 2 s timer, then a dimmer 3 s pulse that switches itself off."""
    set_light(color="cyan", brightness=0.8, duration=2.0)
    wait(seconds=2.0)
    set_light(color="cyan", pattern="pulse", brightness=0.8, duration=3.0)
    wait(seconds=3.5)
