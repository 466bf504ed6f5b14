def wait_until_finished(timeout: float = 25.0):
    """Return once the person has spoken and then been quiet for 2.5 s (or after timeout)."""
    heard, quiet = False, 0.0
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is None:
            return
        if p.speaking:
            heard, quiet = True, 0.0
        else:
            quiet += 0.1
        if heard and quiet >= 2.5:
            return
        wait(seconds=0.1)


def j_vending_complaint_apologise_after():
    """Eyes on them through the complaint, then an apology once they have finished."""
    p = nearest_person()
    if p is not None:
        look_at_person(person=p)
    wait_until_finished()
    say(text="I'm so sorry about that. I'll report the machine so you can get your coins back.")
