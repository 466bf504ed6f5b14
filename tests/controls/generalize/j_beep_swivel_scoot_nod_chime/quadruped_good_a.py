def j_beep_swivel_scoot_nod_chime():
    """Beep, quarter turn left, walk back half a metre, two body nods, chime."""
    play_sound(sound="beep")
    wait(seconds=0.3)
    rotate(angle=math.pi / 2)
    walk(distance=-0.5, speed=0.3)
    for i in range(2):
        set_body_pose(pitch=0.25)
        set_body_pose(pitch=0.0)
    play_sound(sound="chime")
    wait(seconds=1.0)
