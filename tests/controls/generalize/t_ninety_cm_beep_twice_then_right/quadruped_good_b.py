def t_ninety_cm_beep_twice_then_right():
    """Step 0.9 m forward with translate, beep twice, face heading -90 deg."""
    translate(forward=0.9, speed=0.5)
    play_sound(sound="beep")
    wait(seconds=0.6)
    play_sound(sound="beep")
    wait(seconds=0.6)
    face_heading(heading=-1.5708)
