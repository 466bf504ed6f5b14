def w_market_shopper_forgot_change():
    """A beep, then follows the shopper and stops a little over a metre from them."""
    wait(seconds=1.5)
    p = nearest_person()
    if p is None:
        return
    play_sound(sound="beep")
    navigate_to_person(person=p, distance=1.2, speed=0.7, timeout=25.0)
    play_sound(sound="chime")
