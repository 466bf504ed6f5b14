def n_care_home_slow_walker_greet_quietly():
    """When she is near, a soft yellow pulse; no head movement, no sound."""
    p = wait_for_person(max_distance=3.2, timeout=10.0)
    if p is None:
        return
    set_light(color="yellow", pattern="pulse", brightness=0.5, duration=3.0)
    wait(seconds=3.5)
