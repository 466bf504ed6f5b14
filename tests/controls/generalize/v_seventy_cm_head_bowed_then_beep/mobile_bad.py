def v_seventy_cm_head_bowed_then_beep():
    """Drives with the head level and only bows afterwards."""
    move_forward(distance=0.7)
    tilt_head(angle=0.5)
    tilt_head(angle=0.0)
    play_sound(sound="beep")
    wait(seconds=0.4)
