def h_dark_quiet_four_then_two_alerts():
    """LEDs off, wait 4.5 s, two alerts a second apart."""
    leds_off()
    wait(seconds=4.5)
    play_sound(sound="alert")
    wait(seconds=1.0)
    play_sound(sound="alert")
