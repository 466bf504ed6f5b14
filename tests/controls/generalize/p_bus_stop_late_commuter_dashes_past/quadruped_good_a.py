def p_bus_stop_late_commuter_dashes_past():
    """Stands still, following her with its body yaw."""
    for i in range(60):
        p = nearest_person()
        if p is not None and p.distance <= 5.0:
            set_body_pose(yaw=max(-0.5, min(0.5, p.bearing)), speed_scale=1.0)
        wait(seconds=0.1)
    set_body_pose()
