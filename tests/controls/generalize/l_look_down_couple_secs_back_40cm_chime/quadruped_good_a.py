def l_look_down_couple_secs_back_40cm_chime():
    """Pitches its nose down for two seconds, stands level, walks back 40 cm, chimes."""
    set_body_pose(pitch=0.35)
    wait(seconds=2.0)
    stand()
    walk(distance=-0.4)
    play_sound(sound="chime")
    wait(seconds=1.0)
