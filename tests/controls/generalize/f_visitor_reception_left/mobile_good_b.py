def wait_until_stopped(timeout: float = 10.0):
    """Wait until the nearest person has come close and stopped walking; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance < 2.5 and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def f_visitor_reception_left():
    """Face them, a welcome with a light, then the directions in a second sentence."""
    p = wait_until_stopped()
    if p is None:
        return
    face_person(person=p)
    look_at_person(person=p)
    set_light(color="green", duration=3.0)
    say(text="Hi there, welcome!")
    say(text="You'll find reception just down the hall, on your left.")
