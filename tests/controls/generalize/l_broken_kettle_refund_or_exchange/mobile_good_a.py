def l_broken_kettle_refund_or_exchange():
    """Hears the customer out: once they have said something and then been quiet for 0.7 s, it asks."""
    p = nearest_person()
    if p is not None:
        look_at_person(person=p)
    listen(timeout=5.0)
    quiet = 0.0
    while quiet < 0.7:
        p = nearest_person()
        if p is not None and p.speaking:
            quiet = 0.0
        else:
            quiet += 0.1
        wait(seconds=0.1)
    say(text="I'm so sorry about that. Would you prefer a refund or an exchange?")
