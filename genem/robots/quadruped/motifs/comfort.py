def comfort(color: str = "blue", seconds: float = 3.0):
    """Comfort: console someone who is sad or upset (face them, sit close and calm, with a soft light).

    color: colour
    seconds: 1.0..10.0 s
    """
    p = nearest_person()
    if p is not None:
        face_person(person=p, speed=0.6)
    set_leds(color=color, brightness=0.4, duration=seconds + 2.0)
    sit(speed_scale=0.4)
    wait(seconds=seconds)
