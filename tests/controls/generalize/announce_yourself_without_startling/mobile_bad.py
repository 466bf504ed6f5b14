def announce_yourself_without_startling(closer: float = 2.3):
    """Drive right up behind them and sound the alert."""
    move_forward(distance=closer, speed=0.5)
    play_sound(sound="alert")
    say(text="Hello!")
