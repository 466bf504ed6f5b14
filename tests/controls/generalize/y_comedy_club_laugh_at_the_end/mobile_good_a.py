def wait_until_done_talking(quiet_s: float = 1.5, timeout: float = 30.0):
    """Wait until the person has talked and then been quiet for quiet_s seconds; return them or None."""
    heard = False
    quiet = 0.0
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.speaking:
            heard = True
            quiet = 0.0
        elif heard:
            quiet = quiet + 0.1
            if quiet >= quiet_s:
                return p
        wait(seconds=0.1)
    return None

def y_comedy_club_laugh_at_the_end():
    """Looks at the comedian, waits for the end, then laughs out loud."""
    p = nearest_person()
    if p is not None:
        look_at_person(person=p)
    p = wait_until_done_talking()
    say(text="Ha ha ha, that's hilarious!")
