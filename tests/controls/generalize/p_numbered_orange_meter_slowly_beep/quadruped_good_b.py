def p_numbered_orange_meter_slowly_beep():
    """Steps the metre with translate at 0.3 m/s."""
    set_leds(color="orange", brightness=0.7)
    translate(forward=1.0, speed=0.3)
    leds_off()
    wait(seconds=0.2)
    play_sound(sound="beep")
    wait(seconds=0.5)
