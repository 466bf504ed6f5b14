def wait_until_aside(timeout: float = 10.0):
    """Wait until the person has stepped to the side and stopped there."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is None or (abs(p.y) > 0.6 and not p.walking):
            return
        wait(seconds=0.1)


def k_phone_caller_in_the_way():
    """A single beep, a paw lift, then a sidestep and a walk past."""
    play_sound(sound="beep")
    wave_front_leg(leg="right", times=1)
    wait_until_aside()
    translate(left=-0.3)
    walk(distance=4.5, speed=0.4)
