def inspect_thing_at_their_feet(stop_at: float = 1.2, speed: float = 0.4):
    """Turn to them, drive straight over, then a curious look down with a cyan light, glancing at it twice."""
    listen(timeout=5.0)
    p = nearest_person()
    if p is None:
        return
    face_person(person=p, speed=1.0)
    move_forward(distance=p.distance - stop_at, speed=speed)
    set_light(color="cyan", pattern="pulse", brightness=0.6, duration=4.0)
    for i in range(2):
        tilt_head(angle=0.5, speed=1.2)
        wait(seconds=0.8)
        tilt_head(angle=0.1, speed=1.2)
    look_forward(speed=1.0)
