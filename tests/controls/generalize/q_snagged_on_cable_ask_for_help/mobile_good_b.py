def wait_until_waving(timeout: float = 10.0):
    """Return the person once they wave, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def q_snagged_on_cable_ask_for_help():
    """When they wave, plays the alert sound and blinks orange, looking at them, without turning its base."""
    p = wait_until_waving()
    if p is None:
        return
    look_at_person(person=p)
    play_sound(sound="alert")
    set_light(color="orange", pattern="blink", duration=3.0)
    wait(seconds=3.0)
