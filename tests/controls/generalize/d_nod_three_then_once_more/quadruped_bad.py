def d_nod_three_then_once_more(times: int = 3, pitch: float = 0.3):
    """Three body nods and a pause (wrong: the one more nod never comes)."""
    for i in range(times):
        set_body_pose(pitch=pitch, speed_scale=0.8)
        set_body_pose(pitch=0.0, speed_scale=0.8)
    wait(seconds=1.0)
