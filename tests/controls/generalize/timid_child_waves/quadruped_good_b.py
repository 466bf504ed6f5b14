def wait_for_wave(timeout: float = 12.0):
    """Wait until the person waves; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def timid_child_waves(lower: float = 0.1):
    """Turn to the child, crouch a little to look smaller and give a happy sound."""
    p = wait_for_wave(timeout=12.0)
    if p is None:
        return
    face_person(person=p, speed=0.8)
    set_body_pose(height=-lower, pitch=0.1, speed_scale=0.4)
    play_sound(sound="happy")
    wait(seconds=2.0)
    stand(speed_scale=0.4)
