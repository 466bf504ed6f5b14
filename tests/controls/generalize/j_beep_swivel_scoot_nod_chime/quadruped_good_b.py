def j_beep_swivel_scoot_nod_chime():
    """Backs off with translate, nods slowly, chimes last."""
    play_sound(sound="beep")
    rotate(angle=1.57, speed=0.8)
    translate(forward=-0.5, speed=0.25)
    for i in range(2):
        set_body_pose(pitch=0.3, speed_scale=0.4)
        set_body_pose(pitch=0.0, speed_scale=0.4)
    wait(seconds=0.2)
    play_sound(sound="chime")
    wait(seconds=1.0)
