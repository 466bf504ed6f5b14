def wait_until_aside(timeout: float = 10.0):
    """Wait until the person has stepped to the side and stopped there."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is None or (abs(p.y) > 0.6 and not p.walking):
            return
        wait(seconds=0.1)


def i_doorway_orange_twice_no_sound():
    """Two longer orange flashes by hand, a look at them, then a slow drive through."""
    p = nearest_person()
    if p is not None:
        look_at_person(person=p)
    for i in range(2):
        set_light(color="orange", brightness=0.8)
        wait(seconds=0.5)
        lights_off()
        wait(seconds=0.5)
    wait_until_aside()
    look_forward()
    navigate_to(x=4.5, y=-0.3, speed=0.3)
