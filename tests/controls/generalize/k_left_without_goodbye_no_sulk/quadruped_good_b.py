def wait_until_walking(timeout: float = 10.0):
    """Return the person once they have set off, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None


def k_left_without_goodbye_no_sulk():
    """A chime and two white blinks as they go, facing them."""
    p = wait_until_walking()
    if p is None:
        return
    play_sound(sound="chime")
    set_leds(color="white", pattern="blink", duration=1.0)
    face_person(person=p)
    wait(seconds=1.0)
