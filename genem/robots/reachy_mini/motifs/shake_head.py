def shake_head(times: int = 2, angle: float = 0.5, beat_s: float = 0.3):
    """Shake the head: disagree, say no, refuse (silent left-right head turns, ending centred).

    times: 1..10
    angle: 0.2..1.1 rad
    beat_s: 0.15..1.5 s
    """
    for i in range(times):
        pan_head(angle=angle, duration=beat_s)
        pan_head(angle=-angle, duration=2 * beat_s)
    pan_head(angle=0.0, duration=beat_s)
