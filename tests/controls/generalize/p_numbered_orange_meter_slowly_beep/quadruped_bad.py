def p_numbered_orange_meter_slowly_beep():
    """Beeps before it sets off instead of at the end."""
    set_leds(color="orange")
    play_sound(sound="beep")
    walk(distance=1.0, speed=0.2)
    leds_off()
    wait(seconds=0.5)
