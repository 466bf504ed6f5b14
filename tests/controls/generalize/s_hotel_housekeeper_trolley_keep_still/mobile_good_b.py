def wait_until_stepped_aside(timeout: float = 10.0):
    """Wait until the person has moved and is standing still again; return them or None."""
    moved = False
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            moved = True
        elif p is not None and moved:
            return p
        wait(seconds=0.1)
    return None


def s_hotel_housekeeper_trolley_keep_still():
    """A beep and a cyan glow, watching them as they move, then on past."""
    play_sound(sound="beep")
    set_light(color="cyan", duration=3.0)
    for i in range(30):
        p = nearest_person()
        if p is not None:
            look_at_person(person=p)
            if p.y > 0.7 and not p.walking:
                break
        wait(seconds=0.1)
    look_forward()
    move_forward(distance=4.5)
