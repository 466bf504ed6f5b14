def droop(seconds: float = 2.0, keep_pose: bool = True):
    """Droop: look sad, tired or disappointed, the body sinking with the nose down.

    seconds: 0.0..10.0 s
    It stays drooped at the end (as the other robots do) unless keep_pose is False: then it stands back up.
    """
    set_body_pose(height=-0.12, pitch=0.3, speed_scale=0.3)
    wait(seconds=seconds)
    if not keep_pose:
        stand(speed_scale=0.3)
