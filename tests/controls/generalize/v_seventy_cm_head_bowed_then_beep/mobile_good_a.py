def v_seventy_cm_head_bowed_then_beep():
    """Bow the head, drive 0.7 m, raise the head, beep."""
    tilt_head(angle=0.5)
    move_forward(distance=0.7)
    look_forward()
    play_sound(sound="beep")
    wait(seconds=0.4)
