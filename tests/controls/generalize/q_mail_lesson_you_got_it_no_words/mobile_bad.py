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


def q_mail_lesson_you_got_it_no_words():
    """Answers 'Yes, got it!' (wrong: no words)."""
    p = wait_until_done(lines=3)
    if p is None:
        return
    say(text="Yes, got it!")
