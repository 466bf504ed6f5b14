def wait_until_waving(timeout: float = 10.0):
    """Return the person once they are waving, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None

def y_graduation_wave_congratulate():
    """A happy sound and a yellow blink, then 'well done'."""
    p = wait_until_waving()
    if p is None:
        return
    play_sound(sound="happy")
    set_light(color="yellow", pattern="blink", duration=2.0)
    say(text="Well done, you did it!")
