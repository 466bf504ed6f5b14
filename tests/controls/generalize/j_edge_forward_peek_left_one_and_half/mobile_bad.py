def j_edge_forward_peek_left_one_and_half():
    """Edges forward but peeks to the right (wrong direction)."""
    move_forward(distance=1.25, speed=0.25)
    pan_head(angle=-0.6, speed=2.0)
    wait(seconds=1.3)
    look_forward(speed=2.0)
