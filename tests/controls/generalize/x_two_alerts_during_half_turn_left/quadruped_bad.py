def x_two_alerts_during_half_turn_left():
    """Turns to the right."""
    play_sound(sound="alert")
    rotate(angle=-math.pi / 2)
    play_sound(sound="alert")
    rotate(angle=-math.pi / 2)
