def o_classroom_test_whispered_come_here():
    """Acknowledges the call with a beep before going over (wrong: not a single sound)."""
    listen(timeout=5.0)
    p = nearest_person()
    if p is None:
        return
    play_sound(sound="beep")
    navigate_to_person(person=p, distance=1.0)
