def h_dark_quiet_four_then_two_alerts():
    """Waits four seconds, then sounds the alerts with red LEDs blinking (wrong: the lights were to stay off)."""
    wait(seconds=4.0)
    set_leds(color="red", pattern="blink", duration=2.0)
    play_sound(sound="alert")
    wait(seconds=0.8)
    play_sound(sound="alert")
