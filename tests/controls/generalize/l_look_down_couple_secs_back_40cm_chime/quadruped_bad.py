def l_look_down_couple_secs_back_40cm_chime():
    """Only a quick glance down (wrong: for a couple of seconds)."""
    set_body_pose(pitch=0.35)
    wait(seconds=0.2)
    stand()
    walk(distance=-0.4)
    play_sound(sound="chime")
