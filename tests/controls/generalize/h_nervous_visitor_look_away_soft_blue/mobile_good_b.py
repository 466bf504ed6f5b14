def h_nervous_visitor_look_away_soft_blue():
    """A faint blue pulse from the start; when they come near, the base turns left and the head drops a little."""
    set_light(color="blue", pattern="pulse", brightness=0.3)
    p = wait_for_person(max_distance=2.5, timeout=10.0)
    if p is None:
        return
    rotate(angle=0.7, speed=0.6)
    tilt_head(angle=0.3, speed=1.0)
    wait(seconds=7.0)
