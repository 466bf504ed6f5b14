def passerby_dropped_glove(call_distance: float = 2.8, watch_s: float = 8.0):
    """Follow them with the head as they pass; when they come close, an alert sound, an orange blink and a word."""
    called = False
    for i in range(int(watch_s / 0.1)):
        p = nearest_person()
        if p is None:
            break
        look_at_person(person=p, speed=2.5)
        if not called and p.distance <= call_distance:
            play_sound(sound="alert")
            set_light(color="orange", pattern="blink", brightness=1.0, duration=2.0)
            say(text="Hey, your glove!", wait=False)
            called = True
        wait(seconds=0.1)
    look_forward(speed=1.0)
