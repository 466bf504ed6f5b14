def y_fashion_show_front_follows_model():
    """Twists its body to follow her, its base staying put (wrong: not the whole body)."""
    for i in range(100):
        p = nearest_person()
        if p is not None:
            set_body_pose(yaw=max(-0.5, min(0.5, p.bearing)), speed_scale=1.0)
        wait(seconds=0.05)
