def c_turn_around_then_nod_3(nods: int = 3):
    """Rotate half a turn, then three nose-down nods."""
    rotate(angle=math.pi, speed=1.0)
    for i in range(nods):
        set_body_pose(pitch=0.3, speed_scale=0.8)
        set_body_pose(pitch=0.0, speed_scale=0.8)
