def m_night_ward_nurse_silent_nod():
    """Waits until she is nearly in front, then one slow nod without turning to her."""
    for i in range(80):
        p = nearest_person()
        if p is not None and p.distance < 2.8:
            break
        wait(seconds=0.1)
    tilt_head(angle=0.35, speed=0.8)
    tilt_head(angle=0.0, speed=0.8)
    wait(seconds=1.0)
