def wait_until_speaking(timeout: float = 5.0):
    """Return the person once they have started talking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.speaking:
            return p
        wait(seconds=0.1)
    return None


def q_show_listening_no_sound_no_lights():
    """Faces them with a soft green pulse the whole time (wrong: no lights)."""
    p = wait_until_speaking()
    if p is None:
        return
    face_person(person=p)
    set_leds(color="green", pattern="pulse", brightness=0.4, duration=9.0)
    wait(seconds=9.5)
