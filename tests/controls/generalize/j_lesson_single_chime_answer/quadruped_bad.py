def wait_until_asked(timeout: float = 30.0):
    """Return the person once they have finished asking a question (their last words end in '?')."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and "?" in p.last_said and not p.speaking:
            return p
        wait(seconds=0.1)
    return None


def j_lesson_single_chime_answer():
    """Answers with two chimes and a green flash (wrong: a single chime and nothing else)."""
    p = wait_until_asked()
    if p is None:
        return
    set_leds(color="green", duration=1.0)
    play_sound(sound="chime")
    wait(seconds=1.0)
    play_sound(sound="chime")
    wait(seconds=1.0)
