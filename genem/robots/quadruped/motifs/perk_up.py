def perk_up(seconds: float = 1.5, keep_pose: bool = False):
    """Perk up: become alert and interested, stand tall with the nose raised.

    seconds: 0.0..10.0 s
    With keep_pose, keep the perked-up pose at the end instead of standing back up.
    """
    set_body_pose(height=0.08, pitch=-0.15, speed_scale=0.9)
    wait(seconds=seconds)
    if not keep_pose:
        stand(speed_scale=0.6)
