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


def follow_with_eyes(seconds: float):
    """Keep the head on the nearest person for a while."""
    for i in range(int(seconds / 0.1)):
        p = nearest_person()
        if p is None:
            return
        look_at_person(person=p, speed=2.5)
        wait(seconds=0.1)


def f_wave_greet_watch_go():
    """Hello back when they wave, then keep the head on them as they walk on."""
    p = watch_until_waving()
    if p is None:
        return
    say(text="Hello there!", wait=False)
    follow_with_eyes(seconds=7.0)
