def k_sad_three_seconds_no_sound():
    """Droops for barely a second (wrong: about three seconds)."""
    set_body_pose(height=-0.1, pitch=0.3, speed_scale=0.8)
    stand(speed_scale=0.8)
