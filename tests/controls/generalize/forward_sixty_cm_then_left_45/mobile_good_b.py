def forward_sixty_cm_then_left_45(x: float = 0.6, turn: float = 0.785, speed: float = 0.3):
    """Drive to the point 60 cm ahead, pause, then turn left slowly."""
    navigate_to(x=x, y=0.0, speed=speed)
    wait(seconds=0.5)
    rotate(angle=turn, speed=0.5)
