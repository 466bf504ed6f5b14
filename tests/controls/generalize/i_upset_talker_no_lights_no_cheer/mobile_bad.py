def wait_until_finished(timeout: float = 25.0):
    """Return once the person has spoken and then been quiet for 2.5 s (or after timeout)."""
    heard, quiet = False, 0.0
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is None:
            return
        if p.speaking:
            heard, quiet = True, 0.0
        else:
            quiet += 0.1
        if heard and quiet >= 2.5:
            return
        wait(seconds=0.1)


def i_upset_talker_no_lights_no_cheer():
    """Tries to cheer them up with the happy sound (wrong: no cheerful sounds)."""
    p = nearest_person()
    if p is not None:
        look_at_person(person=p)
    wait_until_finished()
    play_sound(sound="happy")
    say(text="Cheer up, it will be fine!")
