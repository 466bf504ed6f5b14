def l_dozen_beeps_light_off():
    """Six beeps (wrong: a dozen is twelve)."""
    for i in range(6):
        play_sound(sound="beep")
        wait(seconds=0.5)
