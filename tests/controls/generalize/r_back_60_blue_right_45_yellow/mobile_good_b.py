def r_back_60_blue_right_45_yellow():
    """The same more slowly, with a world heading for the turn and the light off at the end."""
    set_light(color="blue", brightness=0.7)
    move_forward(distance=-0.6, speed=0.3)
    set_light(color="yellow", brightness=0.7)
    face_heading(heading=-0.7854, speed=0.5)
    lights_off()
