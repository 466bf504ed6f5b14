def wait_until_waving(timeout: float = 15.0):
    """Return the person once they are waving, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def p_kindergarten_child_claps_at_you():
    """A happy sound, a green glow and a cheerful hello, staying put."""
    p = wait_until_waving()
    if p is None:
        return
    look_at_person(person=p)
    play_sound(sound="happy")
    set_light(color="green", duration=2.0)
    say(text="Yay! Hello there, I'm happy to see you too!")
