def drive_back_and_forth(times: int = 2, metres: float = 0.4, speed: float = 0.4):
    """Drive back and forth: forward a short way and back again, a few times, ending where it started (pacing,
    restless, or showing the way is blocked).

    times: 1..6
    metres: 0.1..1.5 m
    speed: 0.1..0.8 m/s
    """
    for i in range(times):
        move_forward(distance=metres, speed=speed)
        move_forward(distance=-metres, speed=speed)
