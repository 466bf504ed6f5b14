def c_greet_passerby_no_lights_in_place():
    """Greet them with a friendly yellow blink (wrong: it uses the light)."""
    p = wait_for_person(max_distance=3.2, timeout=10.0)
    if p is None:
        return
    look_at_person(person=p, speed=2.0)
    set_light(color="yellow", pattern="blink", duration=2.0)
    say(text="Hello!")
