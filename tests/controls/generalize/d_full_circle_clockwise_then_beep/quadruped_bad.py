def d_full_circle_clockwise_then_beep(speed: float = 1.0):
    """Beep, then the clockwise turn (wrong: the beep comes first, not after)."""
    play_sound(sound="beep")
    rotate(angle=-2 * math.pi, speed=speed)
