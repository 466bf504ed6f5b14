def v_beep_left_paw_three_beep():
    """A beep, three waves of the left paw, a beep."""
    play_sound(sound="beep")
    wait(seconds=0.4)
    wave_front_leg(leg="left", times=3)
    play_sound(sound="beep")
    wait(seconds=0.4)
