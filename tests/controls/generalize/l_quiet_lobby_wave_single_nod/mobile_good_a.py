def l_quiet_lobby_wave_single_nod():
    """One nod the moment the receptionist starts waving."""
    for i in range(100):
        p = nearest_person()
        if p is not None and p.waving:
            break
        wait(seconds=0.1)
    tilt_head(angle=0.3)
    tilt_head(angle=0.0)
