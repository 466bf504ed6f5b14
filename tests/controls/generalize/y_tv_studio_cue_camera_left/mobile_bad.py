def y_tv_studio_cue_camera_left():
    """Looks at her for a few seconds, then turns to the camera while she is still talking (wrong: too early)."""
    p = nearest_person()
    if p is not None:
        look_at_person(person=p)
    wait(seconds=3.0)
    pan_head(angle=1.0)
    wait(seconds=8.0)
