def warn(times: int = 3):
    """Warn: signal danger or a problem (alert sounds with the antennas snapping up stiff and the head raised).

    times: 1..10
    """
    set_head_pose(pitch=-0.15, z=0.02, duration=0.3)
    for i in range(times):
        play_sound(sound="alert")
        set_antennas(left=-0.3, right=-0.3, duration=0.1)
        set_antennas(left=0.3, right=0.3, duration=0.1)
        wait(seconds=0.5)
    set_antennas(duration=0.2)
    set_head_pose(duration=0.5)
