def think(seconds: float = 2.0):
    """Think: ponder or consider something (the head tilts up and aside, one antenna turns slowly, then back).

    seconds: 0.5..10.0 s
    """
    set_head_pose(roll=0.2, pitch=-0.25, yaw=0.3, duration=0.8)
    set_antennas(left=0.6, right=0.0, duration=seconds / 2)
    set_antennas(left=-0.3, right=0.0, duration=seconds / 2)
    look_forward(duration=0.8)
    set_antennas(duration=0.3)
