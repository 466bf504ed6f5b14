"""Control (wrong): walks right up to the person before beeping, far too close, and squeezes by at once."""


def excuse(speed: float = 0.5, side: float = 0.45):
    """Walk up to the person, beep, and step past immediately."""
    walk(distance=2.4, speed=speed)
    play_sound(sound="beep")
    translate(forward=1.5, left=-side, speed=0.4)
    walk(distance=1.5, speed=speed)
