def wait_until_leaving(timeout: float = 5.0):
    """Return the person once they start to walk off, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None


def i_end_of_day_goodnight_settle():
    """A chime and a soft blue, "have a lovely evening", a few seconds' wait, then the light off and a deep bow."""
    p = wait_until_leaving()
    if p is None:
        return
    play_sound(sound="chime")
    set_light(color="blue", brightness=0.4)
    say(text="Have a lovely evening!")
    wait(seconds=3.0)
    lights_off()
    tilt_head(angle=0.7, speed=0.3)
