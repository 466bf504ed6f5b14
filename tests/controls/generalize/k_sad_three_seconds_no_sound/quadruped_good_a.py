def k_sad_three_seconds_no_sound():
    """The body low and nose down for three seconds, then standing again."""
    set_body_pose(height=-0.12, pitch=0.3, speed_scale=0.4)
    wait(seconds=3.0)
    stand(speed_scale=0.5)
