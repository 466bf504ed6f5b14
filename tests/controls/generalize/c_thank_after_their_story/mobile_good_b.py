def c_thank_after_their_story(lines: int = 3):
    """Listen to each of their lines with a nod, then a happy sound and a spoken thanks."""
    p = nearest_person()
    if p is None:
        return
    look_at_person(person=p, speed=1.5)
    for i in range(lines):
        heard = listen(timeout=6.0)
        tilt_head(angle=0.25, speed=1.0)
        look_at_person(person=p, speed=1.0)
    wait(seconds=2.5)
    play_sound(sound="happy")
    say(text="Thanks for telling me!")
