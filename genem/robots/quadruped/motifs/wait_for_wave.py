def wait_for_wave(timeout: float = 10.0, still: bool = False):
    """Wait for a wave: watch the person, turned to them, until they wave at you (a greeting is answered once made).

    timeout: 0.0..30.0 s
    With still, wait without moving at all (not even to look at them) until the wave.
    """
    seen = -1
    for i in range(int(timeout / 0.2)):
        p = nearest_person()
        if seen >= 0 and (p is None or not p.waving or i - seen >= 5):
            return  # seen them wave for a moment (or to the end): now answer it
        if p is not None:
            if not still:
                set_body_pose(yaw=max(-0.5, min(0.5, p.bearing)), speed_scale=0.8)
            if p.waving and seen < 0:
                seen = i
        wait(seconds=0.2)
