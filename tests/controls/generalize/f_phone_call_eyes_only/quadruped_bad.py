def keep_facing(seconds: float, speed: float = 1.2):
    """Keep turning the base to face the nearest person for a while."""
    for i in range(int(seconds / 0.1)):
        p = nearest_person()
        if p is None:
            return
        face_person(person=p, speed=speed)
        wait(seconds=0.1)


def f_phone_call_eyes_only():
    """Follows them round with a friendly sound (wrong: it was not to make a sound)."""
    play_sound(sound="happy")
    keep_facing(seconds=9.0)
