def t_stretch_tall_three_seconds():
    """Up with the nose a little raised, a slightly shorter hold, back to neutral."""
    set_body_pose(height=0.1, pitch=-0.1, speed_scale=0.9)
    wait(seconds=2.8)
    set_body_pose(speed_scale=0.9)
