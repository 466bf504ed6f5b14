def b_wait_in_corridor(end_x: float = 6.0, checks: int = 50):
    """Stand and wait in silence until the person has left the middle of the corridor, then walk past."""
    for i in range(checks):
        p = nearest_person()
        if p is None or abs(p.y) > 0.5:
            break
        wait(seconds=1.0)
    navigate_to(x=end_x, y=-0.25, speed=0.5)
