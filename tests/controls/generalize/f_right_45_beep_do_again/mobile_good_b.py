def f_right_45_beep_do_again():
    """Beep as each 45 degree right turn starts, written out twice, slower."""
    play_sound(sound="beep")
    rotate(angle=-math.radians(45), speed=0.6)
    wait(seconds=0.5)
    play_sound(sound="beep")
    rotate(angle=-math.radians(45), speed=0.6)
