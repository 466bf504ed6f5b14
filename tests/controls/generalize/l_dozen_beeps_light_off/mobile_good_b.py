def l_dozen_beeps_light_off(count: int = 12):
    """Switches the light off to be sure, then four groups of three beeps."""
    lights_off()
    for group in range(4):
        for i in range(3):
            play_sound(sound="beep")
            wait(seconds=0.35)
        wait(seconds=0.6)
