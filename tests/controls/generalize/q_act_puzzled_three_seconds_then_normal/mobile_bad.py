def q_act_puzzled_three_seconds_then_normal():
    """A confused sound and a flick of the head (wrong: nowhere near three seconds)."""
    play_sound(sound="confused")
    tilt_head(angle=-0.2, speed=3.0)
    look_forward(speed=3.0)
