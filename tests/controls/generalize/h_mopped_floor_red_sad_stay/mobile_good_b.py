def wait_for_call(timeout: float = 5.0):
    """Return the person once they have started calling, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and (p.speaking or p.last_said):
            return p
        wait(seconds=0.1)
    return None


def h_mopped_floor_red_sad_stay():
    """When called: the sad sound, a blinking red light and a word of explanation, without moving."""
    p = wait_for_call()
    if p is None:
        return
    play_sound(sound="sad")
    set_light(color="red", pattern="blink", duration=2.5)
    say(text="Sorry, the floor is still wet, so I can't come over.")
