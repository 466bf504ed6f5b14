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


def f_wave_greet_watch_go():
    """Says hello, then looks straight ahead again (wrong: it stops watching them)."""
    p = watch_until_waving()
    if p is None:
        return
    say(text="Hello there!")
    look_forward()
    wait(seconds=5.0)
