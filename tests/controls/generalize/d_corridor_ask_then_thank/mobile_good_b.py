def wait_for_aside(timeout: float = 35.0):
    """Wait until the person has stepped to the side and stopped; True if they did."""
    for i in range(int(timeout / 0.2)):
        p = nearest_person()
        if p is None or (abs(p.y) > 0.6 and not p.walking):
            return True
        wait(seconds=0.2)
    return False


def d_corridor_ask_then_thank():
    """Ask politely with a light, then say thanks when alongside them, looking at them."""
    move_forward(distance=0.6, speed=0.3)
    set_light(color="blue", pattern="pulse", brightness=0.6, duration=2.0)
    say(text="Sorry to bother you, may I squeeze past?")
    if wait_for_aside(timeout=35.0):
        navigate_to(x=2.2, y=-0.4, speed=0.4)
        p = nearest_person()
        if p is not None:
            look_at_person(person=p, speed=1.5)
        say(text="Thanks so much.", wait=False)
        look_forward(speed=1.5)
        navigate_to(x=5.0, y=-0.4, speed=0.4)
