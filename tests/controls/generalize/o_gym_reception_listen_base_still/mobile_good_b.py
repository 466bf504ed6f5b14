def wait_until_speaking(timeout: float = 5.0):
    """Return the person once they have started talking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.speaking:
            return p
        wait(seconds=0.1)
    return None



def o_gym_reception_listen_base_still():
    """Looks at them and pulses a soft green light the whole time they talk."""
    p = wait_until_speaking()
    if p is None:
        return
    look_at_person(person=p)
    set_light(color="green", pattern="pulse", brightness=0.5, duration=9.5)
    wait(seconds=10.0)
