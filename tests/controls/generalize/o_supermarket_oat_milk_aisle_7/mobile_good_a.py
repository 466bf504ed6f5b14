def wait_until_stopped(timeout: float = 15.0):
    """Return the person once they have come up and stopped within 2.5 m, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= 2.5 and not p.walking:
            return p
        wait(seconds=0.1)
    return None



def o_supermarket_oat_milk_aisle_7():
    """Once the shopper has stopped: eye contact and the aisle number."""
    p = wait_until_stopped()
    if p is None:
        return
    look_at_person(person=p)
    say(text="The oat milk is in aisle 7.")
