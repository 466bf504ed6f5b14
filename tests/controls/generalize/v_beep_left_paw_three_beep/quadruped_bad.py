def v_beep_left_paw_three_beep():
    """Waves with the default (right) paw."""
    play_sound(sound="beep")
    wait(seconds=0.4)
    wave_front_leg(times=3)
    play_sound(sound="beep")
    wait(seconds=0.4)
