def x_say_turning_left_then_turning_back():
    """Speaks as each turn begins (not waiting), using world headings."""
    say(text="Turning left.", wait=False)
    face_heading(heading=math.pi / 2, speed=0.8)
    wait(seconds=0.5)
    say(text="Turning back!", wait=False)
    wait(seconds=0.3)
    face_heading(heading=0.0, speed=0.8)
