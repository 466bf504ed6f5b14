def n_right_120_two_steps_chime_each():
    """Turns to world headings -60 and -120 deg, slowly, chiming after each."""
    face_heading(heading=math.radians(-60), speed=0.6)
    play_sound(sound="chime")
    wait(seconds=1.0)
    face_heading(heading=math.radians(-120), speed=0.6)
    play_sound(sound="chime")
    wait(seconds=1.0)
