def f_phone_call_eyes_only():
    """Turn by their bearing, step by step, silently."""
    for i in range(45):
        p = nearest_person()
        if p is None:
            return
        if abs(p.bearing) > 0.1:
            rotate(angle=p.bearing, speed=1.2)
        wait(seconds=0.2)
