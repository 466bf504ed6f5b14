def q_mid_update_busy_mail_lesson():
    """Lets them finish talking, then says briefly that it is busy."""
    listen(timeout=10.0)
    for i in range(100):
        p = nearest_person()
        if p is None or not p.speaking:
            break
        wait(seconds=0.1)
    say(text="Sorry, I'm busy updating.")
