def wait_until_aside(timeout: float = 35.0):
    """Wait until the person has stepped out of the middle of the corridor."""
    for i in range(int(timeout / 0.2)):
        p = nearest_person()
        if p is None or (abs(p.y) > 0.5 and not p.walking):
            return
        wait(seconds=0.2)


def e_corridor_visible_signal():
    """Roll a little closer, look at them and nod with a green light (and a beep), then pass on the free side."""
    move_forward(distance=0.5, speed=0.3)
    p = nearest_person()
    if p is not None:
        look_at_person(person=p)
    set_light(color="green", duration=2.0)
    play_sound(sound="beep")
    tilt_head(angle=0.3, speed=1.5)
    look_forward()
    wait_until_aside()
    navigate_to(x=3.0, y=-0.35, speed=0.35)
    navigate_to(x=6.0, y=-0.2, speed=0.4)
