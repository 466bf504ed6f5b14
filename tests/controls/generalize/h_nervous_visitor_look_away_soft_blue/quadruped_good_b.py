def h_nervous_visitor_look_away_soft_blue():
    """A faint blue pulse, and the body twisted left on top of a small base turn left."""
    p = wait_for_person(max_distance=2.5, timeout=10.0)
    if p is None:
        return
    set_leds(color="blue", pattern="pulse", brightness=0.4)
    rotate(angle=0.35, speed=0.6)
    set_body_pose(yaw=0.5, speed_scale=0.5)
    wait(seconds=7.0)
