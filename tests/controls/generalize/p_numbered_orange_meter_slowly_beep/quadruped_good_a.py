def p_numbered_orange_meter_slowly_beep():
    """Orange LEDs, a slow metre, LEDs off, one beep."""
    set_leds(color="orange")
    walk(distance=1.0, speed=0.2)
    leds_off()
    play_sound(sound="beep")
    wait(seconds=0.5)
