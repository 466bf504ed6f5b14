def r_left_about_face_beep_halfway():
    """Two quarter turns to the left with a beep between them."""
    rotate(angle=1.5708)
    play_sound(sound="beep")
    rotate(angle=1.5708)
