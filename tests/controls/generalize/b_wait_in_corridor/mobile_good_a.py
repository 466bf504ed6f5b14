def b_wait_in_corridor(end_x: float = 6.0, checks: int = 50):
    """Wait quietly, checking every second whether the person has moved out of the middle, then drive past."""
    for i in range(checks):
        p = nearest_person()
        if p is None or abs(p.y) > 0.5:
            break
        wait(seconds=1.0)
    navigate_to(x=end_x, y=-0.2, speed=0.4)
