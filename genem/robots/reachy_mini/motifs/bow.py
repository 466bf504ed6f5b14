def bow(depth: float = 0.6, hold_s: float = 1.0, seconds: float = 1.2):
    """Bow: thank someone, show respect or humility (the head bows and sinks slowly, holds, and rises).

    depth: 0.3..0.65 rad
    hold_s: 0.0..5.0 s
    seconds: 0.4..4.0 s
    """
    look_forward(duration=0.6)
    set_head_pose(pitch=depth, z=-0.02, duration=seconds)
    wait(seconds=hold_s)
    set_head_pose(pitch=0.0, z=0.0, duration=seconds)
