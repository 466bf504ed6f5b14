def forward_sixty_cm_then_left_45(forward: float = 0.6, turn: float = 0.785):
    """Step forward without turning, stand still a moment, then turn left slowly."""
    translate(forward=forward, left=0.0, speed=0.3)
    stand(speed_scale=0.5)
    rotate(angle=turn, speed=0.5)
