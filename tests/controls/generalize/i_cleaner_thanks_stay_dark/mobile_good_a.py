def wait_until_stopped(timeout: float = 10.0):
    """Return the person once they have walked up and stopped within 2.5 m, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance <= 2.5:
            return p
        wait(seconds=0.1)
    return None


def i_cleaner_thanks_stay_dark():
    """Once they stop: eye contact, a nod and a spoken "you're welcome", lights left off."""
    p = wait_until_stopped()
    if p is None:
        return
    look_at_person(person=p)
    tilt_head(angle=0.3)
    look_at_person(person=p)
    say(text="You're very welcome! The floor looks great.")
