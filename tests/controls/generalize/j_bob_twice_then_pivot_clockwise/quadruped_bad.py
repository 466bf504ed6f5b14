def j_bob_twice_then_pivot_clockwise():
    """Pivots first and bobs after (wrong order)."""
    rotate(angle=-math.pi)
    for i in range(2):
        set_body_pose(pitch=0.25, speed_scale=1.0)
        set_body_pose(pitch=0.0, speed_scale=1.0)
