def c_approach_nervous_dog_slowly(speed: float = 0.25):
    """Look at them and creep over, stopping well short."""
    p = nearest_person()
    if p is None:
        return
    look_at_person(person=p, speed=1.0)
    navigate_to_person(person=p, distance=1.2, speed=speed, timeout=20.0)
