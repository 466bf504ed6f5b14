def wait_until_done(quiet_s: float = 1.0, at_least: float = 6.0, timeout: float = 20.0):
    """Wait until the person has been quiet for quiet_s (and at least at_least seconds have passed)."""
    quiet = 0
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is None:
            return
        if p.speaking:
            quiet = 0
        else:
            quiet = quiet + 1
        if quiet * 0.1 >= quiet_s and i * 0.1 >= at_least:
            return
        wait(seconds=0.1)


def c_thank_after_their_story():
    """Look at them while they talk, wait until they have been quiet a while, then thank them."""
    p = nearest_person()
    if p is None:
        return
    look_at_person(person=p, speed=1.5)
    wait_until_done(quiet_s=1.0, at_least=6.0, timeout=20.0)
    say(text="Thank you for sharing your day with me.")
