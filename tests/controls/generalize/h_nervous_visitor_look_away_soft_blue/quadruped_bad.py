def h_nervous_visitor_look_away_soft_blue():
    """Looks away to the left, but with the blue LEDs at full brightness (wrong: a soft light)."""
    p = wait_for_person(max_distance=2.5, timeout=10.0)
    if p is None:
        return
    set_leds(color="blue", brightness=1.0)
    rotate(angle=0.7, speed=0.8)
    wait(seconds=7.0)
