def l_lost_driver_unit_7_exact_words():
    """Waits for the driver to come within 2 m, turns to face them and says the sentence."""
    p = wait_for_person(max_distance=2.0, timeout=10.0)
    if p is None:
        return
    face_person(person=p, speed=1.2)
    say(text="Unit 7 is the last door on the right.")
    wait(seconds=1.0)
