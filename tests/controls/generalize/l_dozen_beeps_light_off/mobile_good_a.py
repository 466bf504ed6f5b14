def l_dozen_beeps_light_off():
    """Twelve beeps, half a second apart, the light left off."""
    for i in range(12):
        play_sound(sound="beep")
        wait(seconds=0.5)
