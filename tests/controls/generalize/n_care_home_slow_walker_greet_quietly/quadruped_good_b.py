def n_care_home_slow_walker_greet_quietly():
    """When she is near, a dim green glow and a small body nod."""
    p = wait_for_person(max_distance=3.2, timeout=10.0)
    if p is None:
        return
    set_leds(color="green", brightness=0.4, duration=3.0)
    set_body_pose(pitch=0.2, speed_scale=0.4)
    set_body_pose(speed_scale=0.4)
    wait(seconds=2.0)
