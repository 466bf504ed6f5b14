def r_two_nods_confused_one_nod():
    """Quick body nods ended with stand(), the last one as the sound plays."""
    for i in range(2):
        set_body_pose(pitch=0.25, speed_scale=1.0)
        stand(speed_scale=1.0)
    play_sound(sound="confused")
    wait(seconds=0.3)
    set_body_pose(pitch=0.25, speed_scale=1.0)
    stand(speed_scale=1.0)
