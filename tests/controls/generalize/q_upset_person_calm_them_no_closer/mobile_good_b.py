def wait_until_done(lines: int = 3):
    """Hear the person's lines out, then wait until they have stopped talking; return them or None."""
    for i in range(lines):
        listen(timeout=10.0)
    for i in range(100):
        p = nearest_person()
        if p is None or not p.speaking:
            break
        wait(seconds=0.1)
    return nearest_person()


def q_upset_person_calm_them_no_closer():
    """Waits until they have finished, then says something soothing with a dim green glow."""
    wait_until_done(lines=3)
    set_light(color="green", brightness=0.3)
    say(text="It's okay. Take a slow, deep breath. I'm here.")
