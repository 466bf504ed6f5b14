def wake_up(seconds: float = 2.0):
    """Wake up: come slowly to life from sleep (head rises gradually, antennas unfold, then a look around).

    seconds: 1.0..7.0 s
    """
    set_head_pose(pitch=0.0, z=0.0, duration=seconds)
    set_antennas(left=-0.2, right=-0.2, duration=seconds / 2)
    set_antennas(duration=0.3)
    turn_body(angle=0.5, duration=0.8)
    turn_body(angle=-0.5, duration=1.2)
    turn_body(angle=0.0, duration=0.8)
