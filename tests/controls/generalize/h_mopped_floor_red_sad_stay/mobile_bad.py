def wait_for_call(timeout: float = 5.0):
    """Return the person once they have started calling, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and (p.speaking or p.last_said):
            return p
        wait(seconds=0.1)
    return None


def h_mopped_floor_red_sad_stay():
    """Shows red and plays the sad sound, then drives over anyway (wrong: it was to stay put)."""
    p = wait_for_call()
    if p is None:
        return
    set_light(color="red", duration=2.0)
    play_sound(sound="sad")
    wait(seconds=1.0)
    navigate_to_person(person=p, distance=1.0, timeout=10.0)
