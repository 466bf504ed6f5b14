def r_beep_set_off_chime_arrive():
    """Drives the metre and then beeps and chimes (wrong: the beep is not as it sets off)."""
    move_forward(distance=1.0)
    play_sound(sound="beep")
    wait(seconds=0.3)
    play_sound(sound="chime")
    wait(seconds=0.8)
