def wait_until_aside(timeout: float = 10.0):
    """Wait until the person has stepped to the side of the corridor."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is None or abs(p.y) > 0.6:
            return
        wait(seconds=0.1)


def h_corridor_five_seconds_then_beep():
    """Watch them for six seconds, beep, then once they have moved go past slowly, keeping to the right."""
    for i in range(60):
        p = nearest_person()
        if p is not None:
            look_at_person(person=p)
        wait(seconds=0.1)
    play_sound(sound="beep")
    wait_until_aside()
    look_forward()
    navigate_to(x=2.0, y=-0.5, speed=0.4)
    navigate_to(x=5.5, y=-0.5, speed=0.4)
