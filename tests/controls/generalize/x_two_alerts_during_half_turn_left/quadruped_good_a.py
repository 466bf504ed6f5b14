def x_two_alerts_during_half_turn_left():
    """An alert at the start of each quarter of the half turn."""
    play_sound(sound="alert")
    rotate(angle=math.pi / 2)
    play_sound(sound="alert")
    rotate(angle=math.pi / 2)
