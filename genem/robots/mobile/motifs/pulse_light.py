def pulse_light(color: str = "blue", seconds: float = 3.0):
    """Pulse the light: a colour slowly breathing brighter and dimmer, calm or thinking (the robot stays still).

    color: colour
    seconds: 0.5..30.0 s
    """
    set_light(color=color, pattern="pulse", brightness=1.0, duration=seconds)
    wait(seconds=seconds)
