def follow_with_eyes(seconds: float):
    """Keep the head on the nearest person for a while."""
    for i in range(int(seconds / 0.1)):
        p = nearest_person()
        if p is None:
            return
        look_at_person(person=p, speed=2.5)
        wait(seconds=0.1)


def f_phone_call_eyes_only():
    """Head on them all the way past, without a sound."""
    follow_with_eyes(seconds=9.0)
    look_forward()
