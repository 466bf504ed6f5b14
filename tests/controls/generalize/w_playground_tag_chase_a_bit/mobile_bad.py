def w_playground_tag_chase_a_bit():
    """Plays along with a happy sound and a flash but stays put (wrong: it never chases them)."""
    p = wait_for_person(max_distance=3.0, timeout=10.0)
    if p is None:
        return
    look_at_person(person=p, speed=2.5)
    play_sound(sound="happy")
    set_light(color="green", pattern="blink", duration=2.0)
    wait(seconds=2.0)
