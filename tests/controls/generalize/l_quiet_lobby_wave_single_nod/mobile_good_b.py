def l_quiet_lobby_wave_single_nod():
    """Looks at the receptionist when they wave and gives one slow nod."""
    for i in range(100):
        p = nearest_person()
        if p is not None and p.waving:
            look_at_person(person=p, speed=2.5)
            tilt_head(angle=0.35, speed=1.2)
            look_at_person(person=p, speed=1.2)
            break
        wait(seconds=0.1)
    wait(seconds=1.0)
