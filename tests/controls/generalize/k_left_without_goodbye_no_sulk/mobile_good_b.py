def wait_until_walking(timeout: float = 10.0):
    """Return the person once they have set off, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None


def k_left_without_goodbye_no_sulk():
    """Turns to them, a nod, 'see you later' and a chime."""
    p = wait_until_walking()
    if p is None:
        return
    wait(seconds=0.5)
    face_person(person=p)
    tilt_head(angle=0.25)
    tilt_head(angle=0.0)
    say(text="See you later!")
    play_sound(sound="chime")
    wait(seconds=1.0)
