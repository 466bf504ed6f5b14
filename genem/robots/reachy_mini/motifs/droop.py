def droop(depth: float = 0.5, seconds: float = 2.0):
    """Droop: look sad, tired or disappointed (head and antennas sink slowly over the given time and stay down).

    depth: 0.3..0.65 rad
    seconds: 0.5..4.0 s
    """
    set_antennas(left=1.2, right=1.2, duration=seconds / 2)
    set_head_pose(pitch=depth, z=-0.03, duration=seconds / 2)
