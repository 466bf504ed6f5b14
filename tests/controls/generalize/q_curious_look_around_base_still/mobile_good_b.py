def q_curious_look_around_base_still():
    """Peeks up and left, then down and right, with a little chime of interest, then looks ahead."""
    tilt_head(angle=-0.2, speed=1.0)
    pan_head(angle=0.6, speed=1.0)
    tilt_head(angle=0.3, speed=1.0)
    pan_head(angle=-0.7, speed=1.0)
    play_sound(sound="chime")
    look_forward(speed=1.0)
