def c_turn_around_then_nod_3():
    """Three nods and the turn (wrong: nods first, then turns around)."""
    for i in range(3):
        set_body_pose(pitch=0.3, speed_scale=0.8)
        set_body_pose(pitch=0.0, speed_scale=0.8)
    rotate(angle=math.pi, speed=1.0)
