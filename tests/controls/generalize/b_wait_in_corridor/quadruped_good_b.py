def b_wait_in_corridor(sit_wait: float = 28.0, end_x: float = 5.0):
    """Sit down to show it is content to wait, get up once the way is clear, and walk on past."""
    sit(speed_scale=0.5)
    wait(seconds=sit_wait)
    for i in range(20):
        p = nearest_person()
        if p is None or (abs(p.y) > 0.5 and not p.walking):
            break
        wait(seconds=0.5)
    stand(speed_scale=0.5)
    translate(left=-0.25, speed=0.3)
    walk(distance=end_x, speed=0.5)
