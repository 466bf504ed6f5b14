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

def y_canal_towpath_thank_after_turning():
    """Beeps to ask, rolls past, turns round and says cheers."""
    play_sound(sound="beep")
    p = wait_until_stepped_aside()
    move_forward(distance=4.2, speed=0.4)
    rotate(angle=3.1416)
    p = nearest_person()
    if p is not None:
        look_at_person(person=p)
    say(text="Cheers, thanks for letting me past!")
