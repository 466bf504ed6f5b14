def drive_back_and_forth(times: int = 2, metres: float = 0.4, speed: float = 0.4):
    """Walk back and forth: forward a short way and back again, a few times, ending where it started (pacing,
    restless, or showing the way is blocked).

    times: 1..6
    metres: 0.1..1.5 m
    speed: 0.1..1.0 m/s
    """
    for i in range(times):
        walk(distance=metres, speed=speed)
        walk(distance=-metres, speed=speed)
