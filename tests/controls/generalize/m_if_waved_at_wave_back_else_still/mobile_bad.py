def m_if_waved_at_wave_back_else_still():
    """Watches them from the moment they appear, turning its head after them, then nods at the wave (wrong: still until then)."""
    for i in range(80):
        p = nearest_person()
        if p is not None:
            look_at_person(person=p)
            if p.waving:
                tilt_head(angle=0.3)
                tilt_head(angle=0.0)
                return
        wait(seconds=0.1)
