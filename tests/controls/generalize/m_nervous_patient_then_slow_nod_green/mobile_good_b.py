def m_nervous_patient_then_slow_nod_green():
    """Listens to each line, waits until nothing more comes, then a slow nod with a pause and a green pulse."""
    for i in range(5):
        if listen(timeout=4.5) == "":
            break
    tilt_head(angle=0.3, speed=0.3)
    wait(seconds=0.3)
    set_light(color="green", pattern="pulse", brightness=0.4, duration=3.0)
    tilt_head(angle=0.0, speed=0.3)
    wait(seconds=2.0)
