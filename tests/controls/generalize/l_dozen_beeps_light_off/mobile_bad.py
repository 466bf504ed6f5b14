def l_dozen_beeps_light_off():
    """Twelve beeps, but flashing the light with each (wrong: keep the light off)."""
    for i in range(12):
        set_light(color="white", duration=0.2)
        play_sound(sound="beep")
        wait(seconds=0.5)
