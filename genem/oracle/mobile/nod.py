"""Oracle animator: Nod (mobile robot).

Two nods of the head, the second a little shallower than the first, with a small upward
rebound between them so the motion reads as a natural "yes" rather than a mechanical bounce.
"""


def dip_head(depth: float = 0.3, rebound: float = 0.05, speed: float = 1.2):
    """Tilt the head down by `depth` and bring it back up, ending `rebound` above level."""
    tilt_head(angle=depth, speed=speed)
    tilt_head(angle=-rebound, speed=speed)


def nod(nod_depth: float = 0.3, nod_speed: float = 1.2, times: int = 2, decay: float = 0.8,
        pause: float = 0.1):
    """Nod the head: tilt it down and back up `times` times (each nod `decay` times the last), then settle level."""
    look_forward(speed=1.5)
    depth = nod_depth
    for i in range(times):
        dip_head(depth=depth, rebound=0.05, speed=nod_speed)
        wait(seconds=pause)
        depth = depth * decay
    tilt_head(angle=0.0, speed=nod_speed * 0.5)
