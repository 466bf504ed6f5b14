def wait_until_aside(timeout: float = 10.0):
    """Wait until the person has stepped to the side and stopped there."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is None or (abs(p.y) > 0.6 and not p.walking):
            return
        wait(seconds=0.1)


def k_phone_caller_in_the_way():
    """A soft chime, a slow approach once they have moved, and past them."""
    play_sound(sound="chime")
    wait_until_aside()
    wait(seconds=0.5)
    navigate_to(x=4.5, y=-0.3, speed=0.3)
