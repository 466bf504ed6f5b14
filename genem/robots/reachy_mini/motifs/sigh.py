def sigh(seconds: float = 2.5):
    """Sigh: a quiet, weary let-down (head and antennas sink and slowly rise again).

    seconds: 1.5..5.0 s
    """
    set_antennas(left=0.6, right=0.6, duration=0.4 * seconds)
    set_head_pose(pitch=0.35, z=-0.015, duration=0.4 * seconds)
    set_head_pose(pitch=0.0, z=0.0, duration=0.6 * seconds)
    set_antennas(duration=0.3)
