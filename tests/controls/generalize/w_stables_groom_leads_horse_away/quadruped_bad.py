def w_stables_groom_leads_horse_away():
    """A green glow as a silent goodbye (wrong: lights were to stay off)."""
    wait(seconds=2.0)
    set_leds(color="green", duration=3.0)
    wait(seconds=4.0)
