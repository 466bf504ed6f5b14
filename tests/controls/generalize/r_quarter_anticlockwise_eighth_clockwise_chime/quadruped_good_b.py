def r_quarter_anticlockwise_eighth_clockwise_chime():
    """World headings at a gentle speed: face 90 deg left, then 45 deg left, then chime."""
    face_heading(heading=1.5708, speed=0.5)
    face_heading(heading=0.7854, speed=0.5)
    wait(seconds=0.3)
    play_sound(sound="chime")
    wait(seconds=1.0)
