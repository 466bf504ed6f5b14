def x_right_turn_then_look_left():
    """Drive slowly, face -90 deg, glance left and back."""
    move_forward(distance=0.7, speed=0.3)
    face_heading(heading=-math.pi / 2)
    pan_head(angle=1.2, speed=1.0)
    wait(seconds=1.0)
    look_forward()
