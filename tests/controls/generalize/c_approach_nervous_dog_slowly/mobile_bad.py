def c_approach_nervous_dog_slowly():
    """Hurry over, announcing itself (wrong: fast, and not quiet)."""
    p = nearest_person()
    if p is None:
        return
    say(text="Coming!", wait=False)
    navigate_to_person(person=p, distance=1.0, speed=0.8, timeout=10.0)
