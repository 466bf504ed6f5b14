def x_quarter_metre_a_second_for_four_seconds_nod():
    """Nods twice."""
    walk(distance=1.0, speed=0.25)
    set_body_pose(pitch=0.3)
    stand()
    set_body_pose(pitch=0.3)
    stand()
