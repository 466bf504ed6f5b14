def r_left_about_face_beep_halfway():
    """Turns all the way round and beeps at the end (wrong: not halfway)."""
    rotate(angle=3.1416)
    play_sound(sound="beep")
    wait(seconds=0.3)
