def n_station_commuter_in_a_hurry():
    """As they come within reach, one quick paw wave."""
    p = wait_for_person(max_distance=2.2, timeout=10.0)
    if p is None:
        return
    wave_front_leg(leg="right", times=1)
