def wait_for_call(timeout: float = 5.0):
    """Return the person once they have started calling, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and (p.speaking or p.last_said):
            return p
        wait(seconds=0.1)
    return None


def h_mopped_floor_red_sad_stay():
    """When called: eye contact, a red glow and the sad sound, from where it stands."""
    p = wait_for_call()
    if p is None:
        return
    look_at_person(person=p)
    set_light(color="red", duration=2.0)
    play_sound(sound="sad")
    wait(seconds=2.0)
