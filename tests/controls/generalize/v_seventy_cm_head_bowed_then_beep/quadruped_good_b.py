def v_seventy_cm_head_bowed_then_beep():
    """Crouch slightly with the nose down, step forward, beep, then stand tall."""
    set_body_pose(height=-0.05, pitch=0.25)
    translate(forward=0.7, speed=0.3)
    play_sound(sound="beep")
    wait(seconds=0.4)
    set_body_pose()
