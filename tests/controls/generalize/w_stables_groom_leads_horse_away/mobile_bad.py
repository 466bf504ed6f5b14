def w_stables_groom_leads_horse_away():
    """Calls goodbye after them (wrong: it was to keep quiet)."""
    wait(seconds=2.0)
    say(text="Bye! Have a nice ride!")
    wait(seconds=4.0)
