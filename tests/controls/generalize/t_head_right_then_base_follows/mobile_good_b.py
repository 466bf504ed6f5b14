def t_head_right_then_base_follows():
    """Head round, a pause, then world headings in four steps with the head easing back."""
    pan_head(angle=-1.5708, speed=1.0)
    wait(seconds=0.4)
    for k in range(1, 5):
        face_heading(heading=-k * 0.3927, speed=0.8)
        pan_head(angle=-1.5708 + k * 0.3927, speed=1.0)
    look_forward()
