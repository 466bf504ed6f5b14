def c_approach_nervous_dog_slowly():
    """Turn to them, a dim green light, drive straight over slowly, and look down at the dog."""
    p = nearest_person()
    if p is None:
        return
    face_person(person=p, speed=0.5)
    set_light(color="green", pattern="solid", brightness=0.3, duration=8.0)
    move_forward(distance=p.distance - 1.5, speed=0.2)
    tilt_head(angle=0.4, speed=0.5)
    wait(seconds=1.0)
