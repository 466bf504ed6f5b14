def wait_for_wave(timeout: float = 12.0):
    """Wait until the person waves; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def timid_child_waves(greeting: str = "Hello! Hello!"):
    """Rush over to the child, greeting them loudly."""
    p = wait_for_wave(timeout=12.0)
    if p is None:
        return
    look_at_person(person=p, speed=2.0)
    play_sound(sound="happy")
    navigate_to_person(person=p, distance=0.8, speed=0.8, timeout=5.0)
    say(text=greeting)
