def b_birthday_passerby(wish: str = "Happy birthday!", near: float = 3.2, track_steps: int = 25):
    """When the person comes near, wish them a happy birthday and follow them with the head as they pass."""
    p = wait_for_person(max_distance=near, timeout=10.0)
    if p is None:
        return
    look_at_person(p, speed=2.5)
    say(text=wish, wait=False)
    set_light(color="yellow", pattern="wave", duration=3.0)
    for i in range(track_steps):
        p = nearest_person()
        if p is None or p.distance > 4.0:
            break
        look_at_person(p, speed=2.5)
        wait(seconds=0.1)
    look_forward(speed=1.0)
