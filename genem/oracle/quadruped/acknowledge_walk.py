"""Oracle animator: Acknowledge a person walking by (quadruped, walk_by). It cannot speak.

The robot notices the person and turns on the spot to keep facing them as they cross in front of
it; when they are roughly in front it nods with its body, then keeps watching them go and turns
back to its starting heading. It does not walk towards them.
"""


def body_nod(pitch: float = 0.25, speed_scale: float = 0.8):
    """Nod with the body: nose down and back level."""
    set_body_pose(pitch=pitch, speed_scale=speed_scale)
    set_body_pose(pitch=0.0, speed_scale=speed_scale)


def acknowledge_walk(notice_distance: float = 6.0, turn_speed: float = 1.0, nod_pitch: float = 0.25,
                     nod_speed: float = 0.8, nod_bearing: float = 0.3, leave_distance: float = 4.2,
                     watch_time: float = 15.0):
    """Turn to follow a passing person with the body, nod once as they pass in front, then turn back."""
    p = wait_for_person(max_distance=notice_distance, timeout=5.0)
    if p is None:
        return
    turned = 0.0  # how far the robot has turned from its starting heading
    nodded = False
    step = 0.1
    for i in range(int(watch_time / step)):
        p = nearest_person()
        if p is None:
            break
        if nodded and (p.distance > leave_distance or not p.walking):
            break
        if abs(p.bearing) > 0.05:
            turned = turned + p.bearing
            face_person(p, speed=turn_speed)
        if not nodded and abs(turned) < nod_bearing:  # the person is in front of where the robot started
            body_nod(pitch=nod_pitch, speed_scale=nod_speed)
            nodded = True
        wait(seconds=step)
    wait(seconds=0.3)
    rotate(angle=-turned, speed=0.8)
