def wait_four_seconds_then_chime(ticks: int = 8, tick: float = 0.5):
    """Count out the wait in half-second ticks, then chime."""
    for i in range(ticks):
        wait(seconds=tick)
    play_sound(sound="chime")
    wait(seconds=1.0)
