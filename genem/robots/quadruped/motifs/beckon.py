def beckon(times: int = 2, color: str = "green"):
    """Beckon: invite the person to come over (face them, wave a paw towards yourself, a welcoming light).

    times: 1..5
    color: colour
    """
    p = nearest_person()
    if p is not None:
        face_person(person=p, speed=1.0)
    set_leds(color=color, brightness=0.8, duration=1.0 + 1.5 * times)
    wave_front_leg(times=times)
    wait(seconds=0.5)
