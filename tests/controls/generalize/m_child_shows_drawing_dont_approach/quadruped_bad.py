def m_child_shows_drawing_dont_approach():
    """Plays the happy sound straight away, before he has even arrived, and then nothing (wrong: once he shows it)."""
    play_sound(sound="happy")
    wait(seconds=8.0)
