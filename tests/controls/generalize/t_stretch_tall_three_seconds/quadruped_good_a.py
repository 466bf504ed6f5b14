def t_stretch_tall_three_seconds():
    """Body up to the top, three seconds, stand."""
    set_body_pose(height=0.1)
    wait(seconds=3.0)
    stand()
