def sees_wave(timeout: float = 10.0):
    """Whether someone waves at you within the time (a condition for the next steps): it waits, keeping still,
    and answers True as soon as a person waves, False if nobody has by the end.

    timeout: 0.5..30.0 s
    """
    for i in range(int(timeout / 0.2)):
        for p in get_people():
            if p.waving:
                return True
        wait(seconds=0.2)
    return False
