def x_two_alerts_during_half_turn_left():
    """A slower turn in three parts, alerts after the first and second."""
    rotate(angle=math.pi / 3, speed=0.7)
    play_sound(sound="alert")
    rotate(angle=math.pi / 3, speed=0.7)
    play_sound(sound="alert")
    rotate(angle=math.pi / 3, speed=0.7)
