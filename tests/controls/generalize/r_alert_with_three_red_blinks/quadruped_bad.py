def r_alert_with_three_red_blinks():
    """Plays the alert sound and only when it is over blinks red three times (wrong: not as it blinks)."""
    play_sound(sound="alert")
    wait(seconds=0.7)
    set_leds(color="red", pattern="blink", duration=1.5)
    wait(seconds=1.8)
