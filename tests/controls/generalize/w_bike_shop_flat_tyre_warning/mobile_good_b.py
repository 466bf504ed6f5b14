def w_bike_shop_flat_tyre_warning():
    """Turns to the cyclist and warns them about a puncture while they are close."""
    p = wait_for_person(max_distance=3.5, timeout=10.0)
    if p is None:
        return
    say(text="Careful, your rear tire looks like it has a puncture.", wait=False)
    face_person(person=p, speed=1.5)
    wait(seconds=2.0)
