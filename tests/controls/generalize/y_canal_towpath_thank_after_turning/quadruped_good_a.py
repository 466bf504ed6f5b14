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
    """A white light and a beep to ask, walks past, faces him and waves a paw."""
    set_leds(color="white", duration=3.0)
    play_sound(sound="beep")
    p = wait_until_stepped_aside()
    walk(distance=4.5)
    p = nearest_person()
    if p is not None:
        face_person(person=p)
    wave_front_leg(leg="right", times=2)
