def wait_until_done(quiet: float = 1.5, timeout: float = 25.0):
    """Keep the eyes on the speaker until they have said something and then been quiet for ``quiet`` s."""
    heard, silent_for = False, 0.0
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is None:
            return None
        look_at_person(person=p, speed=2.5)
        if p.speaking:
            heard, silent_for = True, 0.0
        else:
            silent_for += 0.1
        if heard and silent_for >= quiet:
            return p
        wait(seconds=0.1)
    return p


def g_missed_it_ask_again():
    """Listen to the end, then ask for the last part again."""
    p = wait_until_done()
    if p is None:
        return
    say(text="Sorry, it's very loud in here and I missed the last part. Could you say it again?")
