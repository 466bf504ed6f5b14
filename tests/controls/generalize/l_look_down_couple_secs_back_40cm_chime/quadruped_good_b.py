def l_look_down_couple_secs_back_40cm_chime():
    """Lowers and pitches down to look at the floor, holds it, then steps back and chimes."""
    set_body_pose(height=-0.05, pitch=0.3, speed_scale=0.4)
    wait(seconds=2.3)
    set_body_pose(speed_scale=0.4)
    translate(forward=-0.4, speed=0.25)
    play_sound(sound="chime")
