def q_act_puzzled_three_seconds_then_normal():
    """Tilts the head up and to the side with the confused sound, holds it about 2.5 s, then looks ahead again."""
    tilt_head(angle=-0.2)
    pan_head(angle=0.3)
    play_sound(sound="confused")
    wait(seconds=2.5)
    look_forward()
