def f_metre_and_half_face_back_quiet():
    """Drive, turn round, and beep to say it is done (wrong: it was to keep quiet)."""
    move_forward(distance=1.5)
    rotate(angle=math.pi)
    play_sound(sound="beep")
