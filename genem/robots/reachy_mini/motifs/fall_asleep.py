def fall_asleep(seconds: float = 3.0):
    """Fall asleep: go to sleep or rest (the head sinks and bows slowly while the antennas fold down).

    seconds: 1.0..7.0 s
    """
    look_forward(duration=0.8)
    set_antennas(left=3.0, right=3.0, duration=seconds / 2)
    set_head_pose(pitch=0.6, z=-0.04, duration=seconds / 2)
