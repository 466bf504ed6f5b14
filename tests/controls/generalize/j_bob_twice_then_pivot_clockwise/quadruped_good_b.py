def j_bob_twice_then_pivot_clockwise():
    """Slower bobs, then a slow pivot right."""
    for i in range(2):
        set_body_pose(pitch=0.3, speed_scale=0.5)
        set_body_pose(pitch=-0.05, speed_scale=0.5)
    stand()
    rotate(angle=-3.14, speed=0.6)
