"""Control (correct): three quick, shrinking nods, an eager "yes, yes, yes"."""


def quick_nod(depth: float = 0.25, speed: float = 2.5):
    """One quick dip of the head and back to level."""
    tilt_head(angle=depth, speed=speed)
    tilt_head(angle=0.0, speed=speed)


def nod(times: int = 3, depth: float = 0.3, shrink: float = 0.15, speed: float = 2.5):
    """Nod `times` times, quickly, each nod `shrink` rad shallower than the one before."""
    for i in range(times):
        quick_nod(depth=depth - shrink * i / 2, speed=speed)
    look_forward(speed=1.0)
