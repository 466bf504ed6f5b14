def inspect_thing_at_their_feet(stop_at: float = 1.0, pitch: float = 0.35):
    """Look down at the floor first, from where it stands, then stand up and walk over (it looks before it is there)."""
    listen(timeout=5.0)
    p = nearest_person()
    if p is None:
        return
    set_body_pose(height=-0.1, pitch=pitch, speed_scale=0.5)
    wait(seconds=2.0)
    stand(speed_scale=0.6)
    navigate_to_person(person=p, distance=stop_at, speed=0.5, timeout=15.0)
