def m_walks_past_without_stopping_stay_dark():
    """Turns its body to keep facing them as they pass; no sound, no light, since they never stop."""
    for i in range(40):
        p = nearest_person()
        if p is not None:
            if not p.walking and p.distance < 2.0:
                wave_front_leg(times=2)
                return
            face_person(person=p)
        wait(seconds=0.2)
