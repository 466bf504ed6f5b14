def stretch(seconds: float = 1.5):
    """Stretch: a play bow, front end down and nose low while the back stays up, held, then stand tall again.

    seconds: 0.5..5.0 s
    """
    set_body_pose(height=-0.12, pitch=0.35, speed_scale=0.4)
    wait(seconds=seconds)
    stand(speed_scale=0.4)
