def x_quarter_metre_a_second_for_four_seconds_nod():
    """Translate 1 m at 0.25 m/s, pause, nod."""
    translate(forward=1.0, speed=0.25)
    wait(seconds=0.3)
    set_body_pose(pitch=0.35, speed_scale=0.8)
    set_body_pose(pitch=0.0, speed_scale=0.8)
