def g_disappointed_then_perk_up():
    """Plays the sad sound without hanging its head (wrong: no drooping at all)."""
    play_sound(sound="sad")
    wait(seconds=3.0)
