def x_two_alerts_during_half_turn_left():
    """Sounds both alerts before turning."""
    play_sound(sound="alert")
    wait(seconds=0.8)
    play_sound(sound="alert")
    wait(seconds=0.8)
    rotate(angle=math.pi)
