def g_still_while_talking_then_nod():
    """Keeps turning and tilting to track them while they talk, then nods (wrong: it does not stay still)."""
    p = nearest_person()
    if p is None:
        return
    for i in range(10):
        set_body_pose(yaw=0.25, pitch=-0.1, speed_scale=0.3)
        set_body_pose(yaw=0.15, pitch=0.0, speed_scale=0.3)
        if not nearest_person().speaking and i > 6:
            break
    wait(seconds=1.0)
    set_body_pose(pitch=0.3)
    set_body_pose(pitch=0.0)
