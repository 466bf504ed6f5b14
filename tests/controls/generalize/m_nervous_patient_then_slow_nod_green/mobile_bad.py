def m_nervous_patient_then_slow_nod_green():
    """Nods after every line while they talk, then the green light (wrong: one nod, once they have finished)."""
    for i in range(3):
        listen(timeout=6.0)
        tilt_head(angle=0.3, speed=0.4)
        tilt_head(angle=0.0, speed=0.4)
    set_light(color="green", brightness=0.5)
    wait(seconds=2.0)
