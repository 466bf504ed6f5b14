def return_to_start(speed: float = 0.4):
    """Return to the start: go back to the spot where the behaviour began (come back, head home).

    speed: 0.1..0.8 m/s
    """
    navigate_to(x=0.0, y=0.0, speed=speed)
