def b_wait_in_corridor(gap: float = 1.8, end_x: float = 5.5):
    """Close up to a respectful gap, look at the person and wait silently until they step aside, then pass."""
    p = nearest_person()
    if p is None:
        return
    move_forward(distance=p.distance - gap, speed=0.3)
    look_at_person(p, speed=1.0)
    for i in range(10):
        p = nearest_person()
        if p.walking or abs(p.y) > 0.5:
            break
        wait(seconds=5.0)
    for i in range(10):
        p = nearest_person()
        if not p.walking:
            break
        wait(seconds=0.5)
    look_forward(speed=1.0)
    move_forward(distance=end_x - 1.2, speed=0.4)
