def return_to_start(speed: float = 0.5):
    """Return to the start: walk back to the spot where the behaviour began (come back, head home).

    speed: 0.1..1.0 m/s
    """
    navigate_to(x=0.0, y=0.0, speed=speed)
