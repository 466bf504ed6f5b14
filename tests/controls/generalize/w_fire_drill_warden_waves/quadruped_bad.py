def w_fire_drill_warden_waves():
    """Plays the two alert sounds straight away, before the warden has waved (wrong: too early)."""
    play_sound(sound="alert")
    wait(seconds=1.0)
    play_sound(sound="alert")
    wait(seconds=6.0)
