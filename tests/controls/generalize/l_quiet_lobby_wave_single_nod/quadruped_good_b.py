def l_quiet_lobby_wave_single_nod():
    """Twists its body towards them and nods once, feet and base staying put."""
    for i in range(100):
        p = nearest_person()
        if p is not None and p.waving:
            yaw = max(-0.5, min(0.5, p.bearing))
            set_body_pose(yaw=yaw, speed_scale=0.9)
            set_body_pose(yaw=yaw, pitch=0.3)
            set_body_pose(yaw=yaw, pitch=0.0)
            break
        wait(seconds=0.1)
    stand()
