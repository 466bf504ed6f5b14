def wait_until_waving(timeout: float = 10.0):
    """Return the person once they are waving, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None

def y_taxi_rank_not_a_taxi():
    """Looks at her and says it is not a taxi."""
    p = wait_until_waving()
    if p is None:
        return
    look_at_person(person=p)
    say(text="Sorry, I'm not a taxi!")
