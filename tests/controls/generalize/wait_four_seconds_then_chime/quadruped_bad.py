def wait_four_seconds_then_chime(seconds: float = 4.0):
    """Chime, then wait `seconds` (the wrong order)."""
    play_sound(sound="chime")
    wait(seconds=seconds)
