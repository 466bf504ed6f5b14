def follow_person(seconds: float = 15.0, gap_m: float = 1.2, speed: float = 0.5):
    """Follow the person: go after someone as they walk, keeping a polite distance behind them and watching them,
    and stop once they stop (or after seconds).

    seconds: 1.0..30.0 s
    gap_m: 0.8..3.0 m
    speed: 0.1..0.8 m/s
    """
    moved = False
    for i in range(int(seconds / 0.5)):
        p = nearest_person()
        if p is None or (moved and not p.walking and p.distance <= gap_m + 0.4):
            return
        look_at_person(person=p, speed=2.0)
        if p.distance > gap_m + 0.2:
            navigate_to_person(person=p, distance=gap_m, speed=speed, timeout=0.5)
            moved = True
        else:
            wait(seconds=0.5)
