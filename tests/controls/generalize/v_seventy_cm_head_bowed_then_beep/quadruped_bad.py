def v_seventy_cm_head_bowed_then_beep():
    """Walks with a level body and bows only once it has arrived."""
    walk(distance=0.7)
    set_body_pose(pitch=0.3)
    stand()
    play_sound(sound="beep")
    wait(seconds=0.4)
