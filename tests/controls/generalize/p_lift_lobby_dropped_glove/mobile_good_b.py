def p_lift_lobby_dropped_glove():
    """A beep to catch his ear, then words, turning the base to him."""
    p = wait_for_person(max_distance=3.0, timeout=10.0)
    if p is None:
        return
    play_sound(sound="beep")
    face_person(person=p)
    say(text="Sir! Your glove, it's on the floor!")
