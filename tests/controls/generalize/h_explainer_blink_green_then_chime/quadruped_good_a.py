def flash_while_talking(timeout: float = 25.0):
    """A short green flash every three seconds while the speaker talks; return once they have been quiet for 2.5 s."""
    heard, quiet, since = False, 0.0, 3.0
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is None:
            return
        if p.speaking:
            heard, quiet = True, 0.0
            if since >= 3.0:
                set_leds(color="green", duration=0.5)
                since = 0.0
        else:
            quiet += 0.1
        since += 0.1
        if heard and quiet >= 2.5:
            return
        wait(seconds=0.1)


def h_explainer_blink_green_then_chime():
    """Faces them, a green flash every few seconds while they talk, a chime once they have finished."""
    p = nearest_person()
    if p is not None:
        face_person(person=p)
    flash_while_talking()
    play_sound(sound="chime")
