def t_stretch_tall_three_seconds():
    """Crouches down instead of stretching up."""
    set_body_pose(height=-0.1)
    wait(seconds=3.0)
    stand()
