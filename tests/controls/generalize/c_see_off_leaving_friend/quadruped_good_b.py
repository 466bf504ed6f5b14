def wait_until_walking(timeout: float = 5.0):
    """Wait until the person starts to walk; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None


def c_see_off_leaving_friend(watch_s: float = 12.0):
    """A chime and a yellow pulse as they go, turning to follow them with the body."""
    p = wait_until_walking(timeout=5.0)
    if p is None:
        return
    set_leds(color="yellow", pattern="pulse", duration=4.0)
    play_sound(sound="chime")
    for i in range(int(watch_s / 0.1)):
        p = nearest_person()
        if p is None:
            break
        face_person(person=p, speed=1.2)
        wait(seconds=0.1)
