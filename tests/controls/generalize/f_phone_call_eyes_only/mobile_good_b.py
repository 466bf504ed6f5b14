def f_phone_call_eyes_only():
    """Turn the base to keep facing them as they pass, silently."""
    for i in range(90):
        p = nearest_person()
        if p is None:
            return
        face_person(person=p, speed=1.5)
        wait(seconds=0.1)
