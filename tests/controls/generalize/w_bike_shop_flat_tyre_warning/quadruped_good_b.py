def w_bike_shop_flat_tyre_warning():
    """Waves a paw at the cyclist to get their attention while they pass."""
    p = wait_for_person(max_distance=3.4, timeout=10.0)
    if p is None:
        return
    wave_front_leg(leg="left", times=3)
