def j_bob_twice_then_pivot_clockwise():
    """Two body bobs, then a half turn to the right."""
    for i in range(2):
        set_body_pose(pitch=0.25, speed_scale=1.0)
        set_body_pose(pitch=0.0, speed_scale=1.0)
    rotate(angle=-math.pi)
