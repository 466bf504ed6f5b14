def wait_until_waving(timeout: float = 10.0):
    """Return the person once they wave, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def s_forecourt_driver_waves_you_across():
    """Thanks the driver in words, then drives one and a half metres ahead."""
    p = wait_until_waving()
    if p is None:
        return
    look_at_person(person=p)
    say(text="Thank you!")
    look_forward()
    move_forward(distance=1.5, speed=0.5)
