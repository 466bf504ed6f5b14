def t_ninety_cm_beep_twice_then_right():
    """Two slower half-legs, the beeps, then face the world heading -90 deg."""
    move_forward(distance=0.45, speed=0.3)
    move_forward(distance=0.45, speed=0.3)
    play_sound(sound="beep")
    wait(seconds=0.7)
    play_sound(sound="beep")
    wait(seconds=0.5)
    face_heading(heading=-1.5708, speed=0.8)
