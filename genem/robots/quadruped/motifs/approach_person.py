def approach_person(distance: float = 1.0, speed: float = 0.5):
    """Approach person: go (walk) up to the nearest person and stop facing them at a given polite distance.

    distance: 0.6..3.0 m
    speed: 0.1..1.0 m/s
    """
    p = nearest_person()
    if p is None:
        p = wait_for_person(max_distance=10.0, timeout=3.0)
    if p is None:
        set_body_pose(yaw=0.4, speed_scale=0.5)
        set_body_pose(yaw=-0.4, speed_scale=0.5)
        set_body_pose(yaw=0.0, speed_scale=0.5)
        return
    navigate_to_person(person=p, distance=distance, speed=speed, timeout=20.0)
    p = nearest_person()
    if p is not None and p.distance < distance - 0.1:
        walk(distance=p.distance - distance, speed=0.3)
