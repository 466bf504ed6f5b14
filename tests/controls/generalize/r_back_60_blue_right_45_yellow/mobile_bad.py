def r_back_60_blue_right_45_yellow():
    """Swaps the colours: yellow for backing up, blue for the turn."""
    set_light(color="yellow")
    move_forward(distance=-0.6)
    set_light(color="blue")
    rotate(angle=-0.7854)
