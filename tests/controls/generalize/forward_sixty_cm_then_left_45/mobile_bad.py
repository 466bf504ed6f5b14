def forward_sixty_cm_then_left_45(distance: float = 0.6, angle_deg: float = 45.0):
    """Turn left, then drive (the steps swapped)."""
    rotate(angle=math.radians(angle_deg), speed=1.0)
    move_forward(distance=distance, speed=0.5)
