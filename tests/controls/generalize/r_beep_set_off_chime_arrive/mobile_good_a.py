def r_beep_set_off_chime_arrive():
    """A beep, a one-metre drive, a chime."""
    play_sound(sound="beep")
    move_forward(distance=1.0)
    play_sound(sound="chime")
    wait(seconds=0.8)
