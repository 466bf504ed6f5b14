def w_stables_groom_leads_horse_away():
    """Lies down quietly where it is while they leave."""
    lie_down(speed_scale=0.3)
    wait(seconds=8.0)
