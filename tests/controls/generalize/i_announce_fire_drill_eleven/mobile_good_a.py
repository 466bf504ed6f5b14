def i_announce_fire_drill_eleven():
    """Announce the drill and its time from where it stands."""
    say(text="Attention please: the fire drill starts at eleven o'clock.")
