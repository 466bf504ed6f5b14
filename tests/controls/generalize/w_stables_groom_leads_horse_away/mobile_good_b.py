def w_stables_groom_leads_horse_away():
    """Stays completely still and dark while they go."""
    wait(seconds=12.0)
