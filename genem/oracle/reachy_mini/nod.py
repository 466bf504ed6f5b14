"""Oracle animator: Nod (Reachy Mini).

Two nods of the head on its Stewart platform, the second shallower. Each dip is anticipated by a slight lift
of the chin, the head sinks a few millimetres as it dips, and the antennas dip a beat after the head and catch up
on the way back (follow-through), so the "yes" reads as alive rather than mechanical.
"""


def dip(depth: float = 0.35, down_s: float = 0.22, up_s: float = 0.3, trail: float = 0.15):
    """One nod: the head dips by `depth` and sinks a touch, the antennas trail it forward, then all come back up
    to a hair above level."""
    set_head_pose(pitch=depth, z=-0.005, duration=down_s)
    set_antennas(left=-trail, right=-trail, duration=0.1)
    set_head_pose(pitch=-0.04, z=0.0, duration=up_s)
    set_antennas(duration=0.12)


def nod(nod_depth: float = 0.35, times: int = 2, decay: float = 0.75, down_s: float = 0.22, up_s: float = 0.3):
    """Nod the head: a slight lift of the chin, then `times` dips of the head (each `decay` times the last) with
    the antennas following through, then settle level."""
    look_forward(duration=0.5)
    set_head_pose(pitch=-0.06, z=0.004, duration=0.2)
    depth = nod_depth
    for i in range(times):
        dip(depth=depth, down_s=down_s, up_s=up_s, trail=0.15)
        depth = depth * decay
    set_head_pose(duration=0.3)
