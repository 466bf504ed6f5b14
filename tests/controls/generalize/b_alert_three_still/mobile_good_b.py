def b_alert_three_still(pause: float = 1.0):
    """Alert, alert, pause, alert: three in all, standing still."""
    play_sound(sound="alert")
    wait(seconds=0.7)
    play_sound(sound="alert")
    wait(seconds=pause)
    play_sound(sound="alert")
    wait(seconds=0.7)
