def l_dozen_beeps_light_off():
    """Twelve beeps, 0.4 s apart, LEDs off."""
    for i in range(12):
        play_sound(sound="beep")
        wait(seconds=0.4)
