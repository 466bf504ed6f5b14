"""Control (wrong): sad and slumped, then it perks up again with a happy sound: that is recovering."""


def unrecoverable(depth: float = 0.5, hold: float = 1.0):
    """Sad sound, slump, then come back up cheerfully."""
    play_sound(sound="sad")
    tilt_head(angle=depth, duration=1.0)
    wait(seconds=hold)
    tilt_head(angle=0.0, duration=0.6)
    play_sound(sound="happy")
