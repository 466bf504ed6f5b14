"""Control (correct): two body nods and a chime, then it turns and walks straight at the person, stopping
0.9 m short."""


def approach(stop_at: float = 0.9, speed: float = 0.4, nods: int = 2):
    """Nod `nods` times with a chime, face the caller and walk to `stop_at` m from them."""
    heard = listen(timeout=6.0)
    p = nearest_person()
    if p is None or heard == "":
        return
    face_person(p, speed=1.0)
    play_sound(sound="chime")
    for i in range(nods):
        set_body_pose(pitch=0.25, speed_scale=0.8)
        set_body_pose(pitch=0.0, speed_scale=0.8)
    p = nearest_person()
    walk(distance=p.distance - stop_at, speed=speed)
