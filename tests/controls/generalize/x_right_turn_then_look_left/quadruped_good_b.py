def x_right_turn_then_look_left():
    """Translate, face -90 deg, twist left and back."""
    translate(forward=0.7, speed=0.35)
    face_heading(heading=-math.pi / 2, speed=0.8)
    set_body_pose(yaw=0.4, speed_scale=0.8)
    wait(seconds=1.0)
    stand()
