def forward_sixty_cm_then_left_45(distance: float = 0.6, angle_deg: float = 45.0):
    """Drive ahead, then turn left in place."""
    move_forward(distance=distance, speed=0.5)
    rotate(angle=math.radians(angle_deg), speed=1.0)
