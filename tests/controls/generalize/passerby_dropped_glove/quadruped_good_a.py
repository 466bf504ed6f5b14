def passerby_dropped_glove(watch_s: float = 4.0):
    """Turn to them as they come near, sound the alert and flash orange, keep facing them a moment."""
    p = wait_for_person(max_distance=3.5, timeout=10.0)
    if p is None:
        return
    face_person(person=p, speed=1.2)
    play_sound(sound="alert")
    set_leds(color="orange", pattern="blink", brightness=1.0, duration=2.0)
    for i in range(int(watch_s / 0.2)):
        p = nearest_person()
        if p is None:
            break
        face_person(person=p, speed=1.2)
        wait(seconds=0.1)
