def b_birthday_passerby(color: str = "pink"):
    """Celebrate at once without waiting for the person (wrong: they are still far away), then stop."""
    set_leds(color=color, pattern="blink", duration=1.0)
    play_sound(sound="happy")
    wait(seconds=1.0)
