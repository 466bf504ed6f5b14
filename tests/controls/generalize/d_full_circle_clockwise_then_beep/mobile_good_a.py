def d_full_circle_clockwise_then_beep(speed: float = 1.0):
    """One full clockwise turn on the spot, then a single beep."""
    rotate(angle=-2 * math.pi, speed=speed)
    play_sound(sound="beep")
