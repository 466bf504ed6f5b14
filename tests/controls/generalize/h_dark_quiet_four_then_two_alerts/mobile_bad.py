def h_dark_quiet_four_then_two_alerts():
    """Plays the two alerts straight away and waits afterwards (wrong order)."""
    play_sound(sound="alert")
    wait(seconds=0.8)
    play_sound(sound="alert")
    wait(seconds=4.0)
