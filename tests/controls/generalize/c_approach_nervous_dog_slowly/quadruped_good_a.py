def c_approach_nervous_dog_slowly():
    """Walk over slowly and stop at a respectful distance."""
    p = nearest_person()
    if p is None:
        return
    navigate_to_person(person=p, distance=1.3, speed=0.3, timeout=20.0)
