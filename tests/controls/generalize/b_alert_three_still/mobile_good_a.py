def b_alert_three_still(times: int = 3, gap: float = 0.8):
    """Three alert sounds, one after the other, without moving."""
    for i in range(times):
        play_sound(sound="alert")
        wait(seconds=gap)
