def bow(depth: float = 0.35, seconds: float = 1.0):
    """Bow: show respect, thank, or say a polite goodbye (lowers the front, holds, rises).

    depth: 0.15..0.4 rad
    seconds: 0.0..10.0 s
    """
    set_body_pose(height=-0.1, pitch=depth, speed_scale=0.5)
    wait(seconds=seconds)
    stand(speed_scale=0.5)
