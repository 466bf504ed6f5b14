def watch_until_waving(timeout: float = 8.0):
    """Keep the eyes on the person until they wave; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None:
            look_at_person(person=p, speed=2.5)
            if p.waving:
                return p
        wait(seconds=0.1)
    return None


def e_wave_back_stay_put():
    """Turn the base to face them, and say hello back when they wave."""
    p = watch_until_waving()
    if p is None:
        return
    face_person(person=p, speed=1.5)
    look_at_person(person=p, speed=2.0)
    say(text="Hello to you too!")
