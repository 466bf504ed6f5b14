"""Control (wrong): greets too early, as soon as it notices someone far away, then ignores them when they stop."""


def acknowledge_stop(greeting: str = "Hello!", depth: float = 0.3, idle: float = 10.0):
    """Say hello and nod the moment someone is noticed, then look away and wait."""
    p = wait_for_person(max_distance=6.0, timeout=10.0)
    say(text=greeting)
    tilt_head(angle=depth, speed=1.5)
    tilt_head(angle=0.0, speed=1.5)
    pan_head(angle=-1.0, speed=1.0)
    wait(seconds=idle)
