def nod_once(depth: float = 0.25):
    """One quick dip of the head and back up."""
    tilt_head(angle=depth, speed=2.0)
    tilt_head(angle=0.0, speed=2.0)


def d_nod_three_then_once_more(pause: float = 1.0):
    """Three quick nods, a pause with a dim light, then a final, deeper nod."""
    nod_once(depth=0.25)
    nod_once(depth=0.25)
    nod_once(depth=0.25)
    set_light(color="blue", pattern="solid", brightness=0.3, duration=pause)
    wait(seconds=pause)
    nod_once(depth=0.4)
