def inspect_thing_at_their_feet(stop_at: float = 1.0, pitch: float = 0.35, look_s: float = 2.0):
    """When called, walk over, then lower the front of the body to look at the floor, and stand again."""
    listen(timeout=5.0)
    p = nearest_person()
    if p is None:
        return
    navigate_to_person(person=p, distance=stop_at, speed=0.5, timeout=15.0)
    set_body_pose(height=-0.1, pitch=pitch, speed_scale=0.5)
    wait(seconds=look_s)
    stand(speed_scale=0.5)
