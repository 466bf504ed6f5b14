def inspect_thing_at_their_feet(stop_at: float = 1.2, speed: float = 0.4):
    """Face them, walk straight over, sniff at the floor with the nose down and a blue light, then stand."""
    listen(timeout=5.0)
    p = nearest_person()
    if p is None:
        return
    face_person(person=p, speed=0.8)
    walk(distance=p.distance - stop_at, speed=speed)
    set_leds(color="blue", pattern="solid", brightness=0.5, duration=3.0)
    set_body_pose(height=-0.2, pitch=0.4, speed_scale=0.4)
    wait(seconds=1.5)
    stand(speed_scale=0.4)
