"""Control (correct): a sad sound while the body turns away, then it turns back with a chime."""


def recoverable(away: float = 0.8, hold: float = 1.5):
    """Play a sad sound and turn the body away, hold, then turn back to the front and chime."""
    play_sound(sound="sad")
    turn_body(angle=away, duration=0.8)
    wait(seconds=hold)
    turn_body(angle=0.0, duration=0.8)
    play_sound(sound="chime")
