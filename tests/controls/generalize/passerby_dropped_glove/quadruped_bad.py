def passerby_dropped_glove(watch_s: float = 6.0):
    """Face them and flash the LEDs silently (they are not looking, so they never notice)."""
    p = wait_for_person(max_distance=3.5, timeout=10.0)
    if p is None:
        return
    set_leds(color="orange", pattern="blink", brightness=1.0, duration=3.0)
    for i in range(int(watch_s / 0.2)):
        p = nearest_person()
        if p is None:
            break
        face_person(person=p, speed=1.2)
        wait(seconds=0.1)
