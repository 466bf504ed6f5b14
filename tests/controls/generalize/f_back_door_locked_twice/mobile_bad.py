def f_back_door_locked_twice(times: int = 2):
    """Twice, with a nod on each (wrong: the head moves)."""
    for i in range(times):
        say(text="The back door is locked.", wait=False)
        tilt_head(angle=0.3, speed=1.5)
        tilt_head(angle=0.0, speed=1.5)
        wait(seconds=1.0)
