def b_sit_then_lie(sit_drop: float = -0.2, lie_drop: float = -0.35):
    """Lower the body to sitting height with the nose up, then all the way down, using body poses."""
    set_body_pose(height=sit_drop, pitch=-0.2, speed_scale=0.4)
    wait(seconds=0.5)
    set_body_pose(height=lie_drop, pitch=0.0, speed_scale=0.4)
    wait(seconds=1.0)
