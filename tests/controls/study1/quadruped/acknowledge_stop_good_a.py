"""Control (correct): faces the person as they arrive; once they stop it nods and waves a front leg (no
sound, no LEDs), and keeps facing them while they stay."""


def acknowledge_stop(pitch: float = 0.25, waves: int = 2, stay: float = 10.0):
    """Face the arriving person; when they stop, nod and wave; keep facing them until they leave."""
    p = wait_for_person(max_distance=6.0, timeout=10.0)
    for i in range(100):
        p = nearest_person()
        if p is None or (not p.walking and p.distance < 2.5):
            break
        face_person(p, speed=1.0)
        wait(seconds=0.1)
    if p is None:
        return
    set_body_pose(pitch=pitch, speed_scale=0.7)
    set_body_pose(pitch=0.0, speed_scale=0.7)
    wave_front_leg(leg="left", times=waves)
    for i in range(int(stay / 0.2)):
        p = nearest_person()
        if p is None or p.walking:
            break
        wait(seconds=0.2)
