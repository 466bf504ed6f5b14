def w_market_shopper_forgot_change():
    """Waits until the shopper stops, then drives over and stops a metre and a half away."""
    moved = False
    for i in range(250):
        p = nearest_person()
        if p is not None and p.walking:
            moved = True
        elif p is not None and moved:
            break
        wait(seconds=0.1)
    p = nearest_person()
    if p is None:
        return
    navigate_to_person(person=p, distance=1.5, speed=0.8)
    say(text="You left your change at the stall.")
