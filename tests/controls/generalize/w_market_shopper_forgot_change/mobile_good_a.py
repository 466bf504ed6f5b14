def w_market_shopper_forgot_change():
    """Calls out and follows the shopper, keeping a little over a metre back until they stop."""
    wait(seconds=1.5)
    p = nearest_person()
    if p is None:
        return
    say(text="Excuse me, you forgot your change!", wait=False)
    navigate_to_person(person=p, distance=1.2, speed=0.7, timeout=25.0)
    say(text="Here's your change.")
