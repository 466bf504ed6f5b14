def confused():
    """Confused: show puzzlement or not understanding (a confused sound, the head rolls one way then the other)."""
    play_sound(sound="confused")
    set_antennas(left=0.6, right=-0.2, duration=0.3)
    roll_head(angle=0.3, duration=0.5)
    set_antennas(left=-0.2, right=0.6, duration=0.3)
    roll_head(angle=-0.3, duration=0.7)
    wait(seconds=0.4)
    roll_head(angle=0.0, duration=0.5)
    set_antennas(duration=0.3)
