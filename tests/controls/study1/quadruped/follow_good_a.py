"""Control (correct): follows further back (about 1.6 m) with short re-planning steps; no LEDs."""


def follow(gap: float = 1.6, speed: float = 0.55, step: float = 1.0, max_time: float = 25.0):
    """Once the person walks, keep `gap` m behind them, re-aiming every `step` s, until they have stood still."""
    for i in range(50):
        p = nearest_person()
        if p is None or p.walking:
            break
        wait(seconds=0.1)
    still = 0
    for i in range(int(max_time / step)):
        p = nearest_person()
        if p is None:
            break
        navigate_to_person(p, distance=gap, speed=speed, timeout=step)
        if p.walking:
            still = 0
        else:
            still = still + 1
        if still >= 2:
            break
