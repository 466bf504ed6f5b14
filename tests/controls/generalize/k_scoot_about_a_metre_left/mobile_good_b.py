def k_scoot_about_a_metre_left():
    """Drive to the spot 0.9 m to the left and stay facing that way."""
    navigate_to(x=0.0, y=0.9, speed=0.4)
