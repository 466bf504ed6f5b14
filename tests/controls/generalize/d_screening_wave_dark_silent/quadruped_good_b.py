def d_screening_wave_dark_silent(watch_s: float = 8.0):
    """Keep turning to follow the person, and dip the body in a silent nod when they wave."""
    nodded = False
    for i in range(int(watch_s / 0.1)):
        p = nearest_person()
        if p is None:
            break
        face_person(person=p, speed=1.2)
        if p.waving and not nodded:
            set_body_pose(pitch=0.3, speed_scale=0.9)
            stand(speed_scale=0.9)
            nodded = True
        wait(seconds=0.1)
