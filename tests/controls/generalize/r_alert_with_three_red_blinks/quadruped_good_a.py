def r_alert_with_three_red_blinks():
    """Starts a red blink for 1.5 s (three blinks at 2 Hz) and the alert sound together."""
    set_leds(color="red", pattern="blink", duration=1.5)
    play_sound(sound="alert")
    wait(seconds=1.8)
