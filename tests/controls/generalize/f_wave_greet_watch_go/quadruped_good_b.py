def face_until_waving(timeout: float = 8.0):
    """Keep turning to face the person until they wave; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None:
            face_person(person=p, speed=1.2)
            if p.waving:
                return p
        wait(seconds=0.1)
    return None


def keep_facing(seconds: float, speed: float = 1.2):
    """Keep turning the base to face the nearest person for a while."""
    for i in range(int(seconds / 0.1)):
        p = nearest_person()
        if p is None:
            return
        face_person(person=p, speed=speed)
        wait(seconds=0.1)


def f_wave_greet_watch_go():
    """A happy sound and a green glow back, then follow them round, a little slower."""
    p = face_until_waving()
    if p is None:
        return
    play_sound(sound="happy")
    set_leds(color="green", duration=2.0)
    keep_facing(seconds=7.0, speed=1.0)
