def wait_until_stopped_near(max_distance: float = 2.5, timeout: float = 10.0):
    """Wait until the person stands still within reach; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance <= max_distance:
            return p
        wait(seconds=0.1)
    return None


def e_acknowledge_no_follow(watch_s: float = 8.0):
    """A body nod and a chime, then only turn on the spot to watch them go."""
    p = wait_until_stopped_near()
    if p is None:
        return
    set_body_pose(pitch=0.3, speed_scale=0.6)
    stand(speed_scale=0.6)
    play_sound(sound="chime")
    for i in range(int(watch_s / 0.5)):
        p = nearest_person()
        if p is None:
            break
        face_person(person=p, speed=1.0)
        wait(seconds=0.5)
