def j_beep_swivel_scoot_nod_chime():
    """Nods only once (wrong count: twice)."""
    play_sound(sound="beep")
    wait(seconds=0.3)
    rotate(angle=math.pi / 2)
    walk(distance=-0.5, speed=0.3)
    set_body_pose(pitch=0.25)
    set_body_pose(pitch=0.0)
    play_sound(sound="chime")
    wait(seconds=1.0)
