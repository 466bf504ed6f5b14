def d_full_circle_clockwise_then_beep(speed: float = 1.0):
    """A full turn and a beep (wrong: anticlockwise, to the left)."""
    rotate(angle=2 * math.pi, speed=speed)
    play_sound(sound="beep")
