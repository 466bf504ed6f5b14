def follow_person(seconds: float = 8.0, gap_m: float = 1.2, speed: float = 0.5):
    """Follow the person: go after someone as they walk, keeping a polite distance behind them and watching them.

    seconds: 1.0..30.0 s
    gap_m: 0.8..3.0 m
    speed: 0.1..0.8 m/s
    """
    for i in range(int(seconds / 1.0)):
        p = nearest_person()
        if p is None:
            return
        look_at_person(person=p, speed=2.0)
        if p.distance > gap_m + 0.2:
            navigate_to_person(person=p, distance=gap_m, speed=speed, timeout=1.0)
        else:
            wait(seconds=1.0)
