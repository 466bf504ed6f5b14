def l_dozen_beeps_light_off(count: int = 12):
    """Makes sure the LEDs are off, then counts out twelve beeps."""
    leds_off()
    n = 0
    while n < count:
        play_sound(sound="beep")
        n += 1
        wait(seconds=0.6)
