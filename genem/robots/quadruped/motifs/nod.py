def nod(times: int = 2, depth: float = 0.25, speed: float = 0.8):
    """Nod: agree, say yes, acknowledge or greet someone with a small or deep nod (dips the body's nose down and back up).

    times: 1..10
    depth: 0.15..0.4 rad
    speed: 0.2..1.0
    """
    for i in range(times):
        set_body_pose(pitch=depth, speed_scale=speed)
        set_body_pose(pitch=0.0, speed_scale=speed)
