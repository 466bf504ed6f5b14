def l_courier_rushing_past_quick_nod():
    """Nods only once the courier is long gone (wrong: as they go by)."""
    wait(seconds=9.0)
    set_body_pose(pitch=0.3)
    set_body_pose(pitch=0.0)
