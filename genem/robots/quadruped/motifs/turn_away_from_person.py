def turn_away_from_person(seconds: float = 5.0, speed: float = 1.0):
    """Turn your back on the person: turn the whole body away from them (hide and seek, no peeking, a snub) and
    keep your back turned to them for a while.

    seconds: 0.0..30.0 s
    speed: 0.2..1.2 rad/s
    """
    p = nearest_person()
    away = math.pi if p is None else (p.bearing - math.pi if p.bearing > 0 else p.bearing + math.pi)
    set_body_pose(yaw=0.0, speed_scale=0.8)
    rotate(angle=away, speed=speed)
    wait(seconds=seconds)
