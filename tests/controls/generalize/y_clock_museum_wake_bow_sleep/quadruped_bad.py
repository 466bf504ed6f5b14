def y_clock_museum_wake_bow_sleep():
    """Stands up and bows, but stays standing (wrong: does not go back to sleep)."""
    stand()
    set_body_pose(pitch=0.3)
    set_body_pose(pitch=0.0)
    wait(seconds=1.0)
