def nod_head(pitch: float = 0.25, times: int = 2):
    """Nod with the body: nose down and back level, a few times."""
    for i in range(times):
        set_body_pose(pitch=pitch, speed_scale=0.8)
        set_body_pose(pitch=0.0, speed_scale=0.8)
