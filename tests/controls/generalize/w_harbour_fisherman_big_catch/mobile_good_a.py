def wait_until_waving(timeout: float = 10.0):
    """Return the person once they are waving, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None

def w_harbour_fisherman_big_catch():
    """When the fisherman waves, looks at him, says wow and plays the happy sound."""
    p = wait_until_waving()
    if p is None:
        return
    look_at_person(person=p)
    say(text="Wow, what a fish!")
    play_sound(sound="happy")
