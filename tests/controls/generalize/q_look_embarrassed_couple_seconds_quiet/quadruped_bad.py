def q_look_embarrassed_couple_seconds_quiet():
    """Dips its nose for a split second (wrong: not a couple of seconds)."""
    set_body_pose(pitch=0.35, speed_scale=1.0)
    stand(speed_scale=1.0)
