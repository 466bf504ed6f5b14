def m_night_ward_nurse_silent_nod():
    """Nods with a soft blue glow (wrong: no lights)."""
    p = wait_for_person(max_distance=3.0, timeout=10.0)
    if p is None:
        return
    set_leds(color="blue", brightness=0.2, duration=2.0)
    set_body_pose(pitch=0.3)
    stand()
    wait(seconds=1.5)
