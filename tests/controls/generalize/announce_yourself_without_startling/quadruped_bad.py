def announce_yourself_without_startling(closer: float = 2.2):
    """Walk right up behind them and sound the alert."""
    walk(distance=closer, speed=0.6)
    play_sound(sound="alert")
