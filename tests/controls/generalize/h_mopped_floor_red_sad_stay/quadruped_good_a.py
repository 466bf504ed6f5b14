def wait_for_call(timeout: float = 5.0):
    """Return the person once they have started calling, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and (p.speaking or p.last_said):
            return p
        wait(seconds=0.1)
    return None


def h_mopped_floor_red_sad_stay():
    """When called: turn on the spot to face them, blink red and play the sad sound."""
    p = wait_for_call()
    if p is None:
        return
    face_person(person=p)
    set_leds(color="red", pattern="blink", duration=2.0)
    play_sound(sound="sad")
    wait(seconds=2.0)
