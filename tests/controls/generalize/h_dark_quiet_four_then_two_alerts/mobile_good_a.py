def h_dark_quiet_four_then_two_alerts():
    """Four dark, silent seconds, then two alerts."""
    wait(seconds=4.0)
    play_sound(sound="alert")
    wait(seconds=0.8)
    play_sound(sound="alert")
