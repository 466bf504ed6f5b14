def perk_up(seconds: float = 1.5):
    """Perk up: become suddenly alert and interested (antennas spring up, the head lifts briskly, then settles).

    seconds: 0.5..10.0 s
    """
    set_antennas(left=-0.2, right=-0.2, duration=0.15)
    set_head_pose(pitch=-0.25, z=0.02, duration=0.3)
    wait(seconds=seconds)
    set_head_pose(pitch=0.0, z=0.0, duration=0.8)
    set_antennas(left=0.0, right=0.0, duration=0.4)
