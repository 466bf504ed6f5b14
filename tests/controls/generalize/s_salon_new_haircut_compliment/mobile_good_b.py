def wait_until_walking(timeout: float = 10.0):
    """Return the person once they have set off walking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None


def s_salon_new_haircut_compliment():
    """A happy sound and a compliment on the style as they go."""
    p = wait_until_walking()
    if p is None:
        return
    play_sound(sound="happy")
    say(text="Love the new style, it really suits you. Bye!")
