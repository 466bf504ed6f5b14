def y_clock_museum_wake_bow_sleep():
    """Stands up, bows by dipping its nose, and lies down again."""
    stand()
    set_body_pose(pitch=0.3)
    set_body_pose(pitch=0.0)
    lie_down()
    wait(seconds=1.0)
