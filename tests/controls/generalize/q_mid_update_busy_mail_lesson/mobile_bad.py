def q_mid_update_busy_mail_lesson():
    """Says it is busy the moment they arrive, over their first words (wrong: it talks over them)."""
    for i in range(100):
        p = nearest_person()
        if p is not None and p.distance <= 2.0 and not p.walking:
            break
        wait(seconds=0.1)
    wait(seconds=0.3)
    say(text="Sorry, I'm in the middle of a software update right now.")
