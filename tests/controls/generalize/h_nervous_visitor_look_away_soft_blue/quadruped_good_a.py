def h_nervous_visitor_look_away_soft_blue():
    """When they arrive: dim blue LEDs and the base turned away to the left until they leave."""
    p = wait_for_person(max_distance=2.5, timeout=10.0)
    if p is None:
        return
    set_leds(color="blue", brightness=0.35)
    rotate(angle=0.7, speed=0.8)
    wait(seconds=7.0)
