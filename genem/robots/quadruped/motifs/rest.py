def rest(seconds: float = 3.0, get_up: bool = True):
    """Rest: lie down flat on the floor for a while, like a nap or being off duty, then get up.

    seconds: 0.0..30.0 s
    Without get_up it stays lying down at the end.
    """
    lie_down(speed_scale=0.6)
    wait(seconds=seconds)
    if get_up:
        stand(speed_scale=0.6)
