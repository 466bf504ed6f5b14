def n_care_home_slow_walker_greet_quietly():
    """When she is near, a gentle paw wave; the base stays still."""
    p = wait_for_person(max_distance=3.0, timeout=10.0)
    if p is None:
        return
    wave_front_leg(leg="left", times=2)
    wait(seconds=1.0)
