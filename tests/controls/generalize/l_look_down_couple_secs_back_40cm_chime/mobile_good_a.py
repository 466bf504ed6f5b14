def l_look_down_couple_secs_back_40cm_chime():
    """Looks down for two seconds, looks up, backs 40 cm, chimes."""
    tilt_head(angle=0.5)
    wait(seconds=2.0)
    look_forward()
    move_forward(distance=-0.4)
    play_sound(sound="chime")
    wait(seconds=1.0)
