def i_wave_meant_for_someone_else():
    """Waves back with a green light and a hello (wrong: it was not to react)."""
    p = wait_for_person(max_distance=3.5, timeout=10.0)
    if p is None:
        return
    look_at_person(person=p)
    set_light(color="green", duration=2.0)
    say(text="Hi there!")
