def passerby_dropped_glove(call_distance: float = 3.0, watch_s: float = 8.0):
    """Track them with the body; two beeps when they are close, then a paw wave after them."""
    beeped = False
    for i in range(int(watch_s / 0.1)):
        p = nearest_person()
        if p is None:
            break
        face_person(person=p, speed=1.2)
        if not beeped and p.distance <= call_distance:
            play_sound(sound="beep")
            wait(seconds=0.4)
            play_sound(sound="beep")
            beeped = True
        wait(seconds=0.1)
    wave_front_leg(leg="right", times=1)
