def g_nap_over_look_left_right():
    """Wakes with a cheerful chime (wrong: without making a sound), then looks around."""
    play_sound(sound="chime")
    tilt_head(angle=0.0, speed=0.4)
    pan_head(angle=0.8, speed=0.8)
    pan_head(angle=-0.8, speed=0.8)
    look_forward(speed=0.8)
