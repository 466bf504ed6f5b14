def v_seventy_cm_head_bowed_then_beep():
    """A deeper bow and a slower drive; beep first, then the head comes up."""
    tilt_head(angle=0.7, speed=1.0)
    move_forward(distance=0.7, speed=0.3)
    play_sound(sound="beep")
    wait(seconds=0.4)
    tilt_head(angle=0.0)
