def announce_yourself_without_startling(color: str = "blue"):
    """From where it stands, a gentle chime and a slow blue pulse; then wait."""
    play_sound(sound="chime")
    set_leds(color=color, pattern="pulse", brightness=0.4, duration=3.0)
    wait(seconds=2.0)
