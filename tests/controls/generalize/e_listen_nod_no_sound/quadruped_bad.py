def e_listen_nod_no_sound(lines: int = 3):
    """Nod with a happy sound each time (wrong: it makes a sound)."""
    p = nearest_person()
    if p is None:
        return
    face_person(person=p, speed=1.0)
    for i in range(lines):
        listen(timeout=10.0)
        wait(seconds=1.0)
        play_sound(sound="happy")
        set_body_pose(pitch=0.3, speed_scale=0.6)
        set_body_pose(pitch=0.0, speed_scale=0.6)
