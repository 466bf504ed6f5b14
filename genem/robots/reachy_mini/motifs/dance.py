def dance(beats: int = 8, beat_s: float = 0.5):
    """Dance: bop along to music (the body sways on the beat, the head bobs and the antennas swing in turn).

    beats: 2..32
    beat_s: 0.3..1.5 s
    """
    for i in range(beats):
        sign = 1.0 if i % 2 == 0 else -1.0
        set_antennas(left=0.5 * sign, right=-0.5 * sign, duration=0.1)
        set_head_pose(roll=0.2 * sign, pitch=0.12, duration=beat_s / 3)
        turn_body(angle=0.25 * sign, duration=beat_s / 3)
        tilt_head(angle=-0.05, duration=beat_s / 3)
    look_forward(duration=0.5)
    set_antennas(duration=0.3)
