def tilt_curious(side: str = "left", seconds: float = 1.5):
    """Tilt curiously: show puzzlement or interest, a cocked head (rolls aside, turns a little, one antenna up).

    side: side
    seconds: 0.0..10.0 s
    """
    sign = 1.0 if side == "left" else -1.0
    set_head_pose(roll=-sign * 0.35, yaw=sign * 0.3, pitch=-0.1, duration=0.6)
    set_antennas(left=0.5 if side == "right" else -0.1, right=0.5 if side == "left" else -0.1, duration=0.3)
    wait(seconds=seconds)
    set_head_pose(duration=0.6)
    set_antennas(duration=0.3)
