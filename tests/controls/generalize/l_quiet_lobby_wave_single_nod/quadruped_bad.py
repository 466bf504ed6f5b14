def l_quiet_lobby_wave_single_nod():
    """Waves a paw back instead of nodding (wrong: a single nod)."""
    for i in range(100):
        p = nearest_person()
        if p is not None and p.waving:
            break
        wait(seconds=0.1)
    wave_front_leg(leg="right", times=2)
