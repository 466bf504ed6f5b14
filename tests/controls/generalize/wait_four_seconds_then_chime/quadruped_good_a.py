def wait_four_seconds_then_chime(seconds: float = 4.0):
    """Do nothing for `seconds`, then chime."""
    wait(seconds=seconds)
    play_sound(sound="chime")
