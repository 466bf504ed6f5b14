def shiver(seconds: float = 1.5):
    """Shiver: tremble with cold or fear (a fast, tiny quiver of the head and antennas).

    seconds: 0.5..5.0 s
    """
    for i in range(max(1, int(round(seconds / 0.2)))):
        set_head_pose(roll=0.05, yaw=0.04, duration=0.05)
        set_antennas(left=0.12, right=-0.12, duration=0.05)
        set_head_pose(roll=-0.05, yaw=-0.04, duration=0.05)
        set_antennas(left=-0.12, right=0.12, duration=0.05)
    set_head_pose(duration=0.1)
    set_antennas(duration=0.1)
