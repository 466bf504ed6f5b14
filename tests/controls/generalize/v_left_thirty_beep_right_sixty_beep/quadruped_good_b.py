def v_left_thirty_beep_right_sixty_beep():
    """To world headings +30 and -30 deg, slowly, with a beep at each."""
    face_heading(heading=0.5236, speed=0.5)
    play_sound(sound="beep")
    wait(seconds=0.6)
    face_heading(heading=-0.5236, speed=0.5)
    play_sound(sound="beep")
    wait(seconds=0.6)
