def h_nervous_visitor_look_away_soft_blue():
    """When they arrive: a dim blue glow and the head turned well to the left while they stay."""
    p = wait_for_person(max_distance=2.5, timeout=10.0)
    if p is None:
        return
    set_light(color="blue", brightness=0.4)
    pan_head(angle=0.8, speed=1.0)
    wait(seconds=8.0)
