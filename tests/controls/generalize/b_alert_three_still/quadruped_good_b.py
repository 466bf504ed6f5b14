def b_alert_three_still(gap: float = 1.2):
    """Three widely spaced alert sounds, motionless."""
    play_sound(sound="alert")
    wait(seconds=gap)
    play_sound(sound="alert")
    wait(seconds=gap)
    play_sound(sound="alert")
