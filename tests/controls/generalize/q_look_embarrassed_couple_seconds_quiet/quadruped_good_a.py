def q_look_embarrassed_couple_seconds_quiet():
    """Ducks low with its nose down for two seconds, then stands again."""
    set_body_pose(height=-0.1, pitch=0.3)
    wait(seconds=2.0)
    stand()
