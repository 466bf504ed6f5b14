def w_market_shopper_forgot_change():
    """Goes right up to the shopper (wrong: it crowds them)."""
    wait(seconds=1.5)
    p = nearest_person()
    if p is None:
        return
    navigate_to_person(person=p, distance=0.5, speed=0.8, timeout=25.0)
    say(text="Your change!")
