def b_thanked_for_bags(nod_pitch: float = 0.25, times: int = 2):
    """Once the person has stopped near, face them and nod the body twice with a happy sound."""
    p = wait_for_person(max_distance=1.8, timeout=15.0)
    if p is None:
        return
    wait(seconds=0.8)
    face_person(nearest_person(), speed=0.8)
    play_sound(sound="happy")
    for i in range(times):
        set_body_pose(pitch=nod_pitch, speed_scale=0.7)
        set_body_pose(pitch=0.0, speed_scale=0.7)
