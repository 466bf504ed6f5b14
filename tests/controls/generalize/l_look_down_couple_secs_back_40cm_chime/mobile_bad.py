def l_look_down_couple_secs_back_40cm_chime():
    """Plays the chime before backing up (wrong order: the chime comes last)."""
    tilt_head(angle=0.5)
    wait(seconds=2.0)
    look_forward()
    play_sound(sound="chime")
    move_forward(distance=-0.4)
