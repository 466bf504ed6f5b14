def s_hotel_housekeeper_trolley_keep_still():
    """Asks and immediately drives on while they are still moving (wrong: it should keep still)."""
    say(text="Excuse me!", wait=False)
    navigate_to(x=5.0, y=0.0, speed=0.5)
