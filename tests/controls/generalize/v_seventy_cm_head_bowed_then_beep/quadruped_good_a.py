def v_seventy_cm_head_bowed_then_beep():
    """Nose down, walk 0.7 m, level the body, beep."""
    set_body_pose(pitch=0.3)
    walk(distance=0.7)
    stand()
    play_sound(sound="beep")
    wait(seconds=0.4)
