def wait_until_finished(quiet_s: float = 2.0, timeout: float = 30.0):
    """Wait until the person has said something and then been quiet for quiet_s; return them."""
    quiet = 0.0
    p = nearest_person()
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is None:
            return None
        if p.speaking or p.last_said == "":
            quiet = 0.0
        else:
            quiet = quiet + 0.1
        if quiet >= quiet_s:
            return p
        wait(seconds=0.1)
    return p


def d_taxi_after_their_story():
    """Look at them while they talk; once they have been quiet for two seconds, tell them about the taxi."""
    p = nearest_person()
    if p is None:
        return
    look_at_person(person=p, speed=1.5)
    p = wait_until_finished(quiet_s=2.0, timeout=30.0)
    if p is not None:
        say(text="Thanks for telling me! By the way, your taxi is waiting outside.")
