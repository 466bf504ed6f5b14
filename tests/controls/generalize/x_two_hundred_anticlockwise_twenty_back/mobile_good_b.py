def x_two_hundred_anticlockwise_twenty_back():
    """The same by world headings, more slowly."""
    face_heading(heading=math.radians(100), speed=0.7)
    face_heading(heading=math.radians(200), speed=0.7)
    wait(seconds=0.3)
    face_heading(heading=math.pi, speed=0.5)
