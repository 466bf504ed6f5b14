def keep_facing(seconds: float, speed: float = 1.2):
    """Keep turning the base to face the nearest person for a while."""
    for i in range(int(seconds / 0.1)):
        p = nearest_person()
        if p is None:
            return
        face_person(person=p, speed=speed)
        wait(seconds=0.1)


def f_keep_facing_leaver():
    """Keep turning to face them until they have stopped at the corner."""
    keep_facing(seconds=17.0, speed=1.0)
