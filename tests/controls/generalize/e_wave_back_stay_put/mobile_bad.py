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
    """Drive over to them to greet them (wrong: it leaves its spot)."""
    p = watch_until_waving()
    if p is None:
        return
    navigate_to_person(person=p, distance=1.0, speed=0.6, timeout=5.0)
    say(text="Hello!")
