def forward_sixty_cm_then_left_45(distance: float = 0.6, angle_deg: float = 45.0):
    """Turn left, then walk (the steps swapped)."""
    rotate(angle=math.radians(angle_deg), speed=0.8)
    walk(distance=distance, speed=0.5)
