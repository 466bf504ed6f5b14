"""Control (wrong): it nods when the person crosses in front, but keeps facing straight ahead all along."""


def acknowledge_walk(pitch: float = 0.25, ahead: float = 0.2):
    """Wait until the person is straight ahead, nod, keep facing ahead."""
    p = wait_for_person(max_distance=6.0, timeout=5.0)
    for i in range(100):
        p = nearest_person()
        if p is None or abs(p.bearing) < ahead:
            break
        wait(seconds=0.1)
    set_body_pose(pitch=pitch, speed_scale=0.8)
    set_body_pose(pitch=0.0, speed_scale=0.8)
    wait(seconds=3.0)
