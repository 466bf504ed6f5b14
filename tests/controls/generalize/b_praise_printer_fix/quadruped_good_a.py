def b_praise_printer_fix(pitch: float = 0.2):
    """Face the speaker, give small body nods while they talk, then a happy sound and a leg wave at the end."""
    p = nearest_person()
    if p is None:
        return
    face_person(p, speed=0.8)
    for i in range(3):
        heard = listen(timeout=6.0)
        set_body_pose(pitch=pitch, speed_scale=0.6)
        set_body_pose(pitch=0.0, speed_scale=0.6)
    wait(seconds=1.5)
    play_sound(sound="happy")
    wave_front_leg(leg="right", times=2)
