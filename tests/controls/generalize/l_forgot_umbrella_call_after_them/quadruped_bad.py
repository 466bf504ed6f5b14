def l_forgot_umbrella_call_after_them():
    """Beeps only once they are far away (wrong: straight away)."""
    wait(seconds=7.0)
    play_sound(sound="alert")
