def b_alert_three_still(times: int = 4):
    """Alert sounds, standing still (wrong: four, not three)."""
    for i in range(times):
        play_sound(sound="alert")
        wait(seconds=0.8)
