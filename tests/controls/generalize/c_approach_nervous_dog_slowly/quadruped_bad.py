def c_approach_nervous_dog_slowly():
    """Trot over happily (wrong: a happy sound and full speed)."""
    p = nearest_person()
    if p is None:
        return
    play_sound(sound="happy")
    navigate_to_person(person=p, distance=1.0, speed=0.8, timeout=10.0)
