def o_cinema_foyer_private_phone_call():
    """Watches the person attentively while they talk (wrong: eyes off them, towards the right)."""
    p = nearest_person()
    if p is None:
        return
    look_at_person(person=p)
    wait(seconds=10.5)
