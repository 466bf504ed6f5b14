def shy(seconds: float = 2.0):
    """Shy: bashful or embarrassed, the gaze drops and turns aside, the antennas fold in, then it looks back.

    seconds: 0.5..6.0 s
    """
    set_antennas(left=-0.4, right=-0.4, duration=0.5)
    set_head_pose(pitch=0.4, yaw=0.5, roll=0.15, z=-0.015, duration=1.0)
    wait(seconds=seconds)
    look_forward(duration=1.0)
    set_antennas(duration=0.5)
