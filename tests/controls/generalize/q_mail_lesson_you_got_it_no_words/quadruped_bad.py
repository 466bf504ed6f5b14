def q_mail_lesson_you_got_it_no_words():
    """Nods once at the first line and never answers the question (wrong: no yes after they ask)."""
    listen(timeout=10.0)
    set_body_pose(pitch=0.25)
    set_body_pose(pitch=0.0)
    wait(seconds=12.0)
