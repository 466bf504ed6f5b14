def w_bike_shop_flat_tyre_warning():
    """As the cyclist comes close, looks at them and warns them about the tyre."""
    p = wait_for_person(max_distance=3.4, timeout=10.0)
    if p is None:
        return
    look_at_person(person=p, speed=2.5)
    say(text="Excuse me, your back tyre looks flat!")
