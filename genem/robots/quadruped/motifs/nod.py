def nod(times: int = 2, depth: float = 0.25, speed: float = 0.8, period_s: float = 0.0):
    """Nod: agree, say yes, acknowledge or greet someone with a small or deep nod (dips the body's nose down and back up).

    times: 1..10
    depth: 0.15..0.4 rad
    speed: 0.2..1.0
    period_s: 0.0..6.0 s
    """
    # period_s: how long each nod takes, down and back up (0: as quick as the speed makes it, 2 * depth / speed s);
    # a longer one holds at the bottom for the rest ("two slow nods, each about two seconds")
    for i in range(times):
        set_body_pose(pitch=depth, speed_scale=speed)
        if period_s > 0:
            wait(seconds=max(0.0, period_s - 2 * depth / speed))
        set_body_pose(pitch=0.0, speed_scale=speed)
