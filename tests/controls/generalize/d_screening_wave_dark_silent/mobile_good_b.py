def d_screening_wave_dark_silent(watch_s: float = 8.0):
    """Follow the person with the head all along, and give two small nods while they wave."""
    nodded = False
    for i in range(int(watch_s / 0.1)):
        p = nearest_person()
        if p is None:
            break
        look_at_person(person=p, speed=2.5)
        if p.waving and not nodded:
            for j in range(2):
                tilt_head(angle=0.2, speed=1.5)
                tilt_head(angle=0.0, speed=1.5)
            nodded = True
        wait(seconds=0.1)
