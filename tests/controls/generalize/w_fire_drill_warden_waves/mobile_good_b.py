def wait_until_waving(timeout: float = 10.0):
    """Return the person once they are waving, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None

def w_fire_drill_warden_waves():
    """Looks at the warden, blinks red and plays the alert sound twice, on the spot."""
    p = wait_until_waving()
    if p is None:
        return
    look_at_person(person=p)
    set_light(color="red", pattern="blink", duration=3.0)
    for i in range(2):
        play_sound(sound="alert")
        wait(seconds=0.8)
