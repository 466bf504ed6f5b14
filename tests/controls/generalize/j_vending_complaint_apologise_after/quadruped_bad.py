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
    """Plays the happy sound when they have finished (wrong: cheer is no apology)."""
    wait_until_finished()
    play_sound(sound="happy")
    wait(seconds=1.0)
