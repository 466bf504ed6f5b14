def wait_until_stopped(timeout: float = 15.0):
    """Return the person once they have come up and stopped within 2.5 m, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= 2.5 and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def n_museum_lost_child_keep_a_metre():
    """Once he stops: eye contact, a soft blue pulse and a few kind words, from where it is."""
    p = wait_until_stopped()
    if p is None:
        return
    look_at_person(person=p)
    set_light(color="blue", pattern="pulse", brightness=0.5)
    say(text="Hello there. Don't worry, we'll find your parents together.")
    wait(seconds=1.5)
